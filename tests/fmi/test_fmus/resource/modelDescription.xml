<?xml version="1.0" encoding="UTF-8"?>
<!-- An FMU that reads resources/value.txt at instantiation (resource.c); value references as there. -->
<fmiModelDescription fmiVersion="2.0" modelName="resource" guid="{vmsim-test-fmu-resource-fmi2}"
    description="The number in resources/value.txt, read at instantiation, as an output" generationTool="vmsim tests (hand-written)">
  <CoSimulation modelIdentifier="resource" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, a resource that cannot be read"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <!-- An output cannot be fixed (FMI 2.0 section 2.2.7): discrete, it does not change after instantiation. -->
    <!-- 2 --><ScalarVariable name="value" valueReference="1" description="the number in resources/value.txt" causality="output" variability="discrete" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
