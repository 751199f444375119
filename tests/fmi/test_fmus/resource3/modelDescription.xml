<?xml version="1.0" encoding="UTF-8"?>
<!-- An FMU that reads resources/value.txt at instantiation (../resource/resource.c); value references as there. -->
<fmiModelDescription fmiVersion="3.0" modelName="resource3" instantiationToken="{vmsim-test-fmu-resource-fmi3}"
    description="The number in resources/value.txt, read at instantiation, as an output" generationTool="vmsim tests (hand-written)">
  <CoSimulation modelIdentifier="resource3" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, a resource that cannot be read"/>
  </LogCategories>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <!-- An output cannot be fixed (the standard's combinations of causality and variability): discrete, it does not change after instantiation. -->
    <Float64 name="value" valueReference="1" description="the number in resources/value.txt" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
