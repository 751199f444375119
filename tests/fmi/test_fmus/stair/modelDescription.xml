<?xml version="1.0" encoding="UTF-8"?>
<!-- A counter stepped by time events at t = 1, 2, 3 ... s (stair.c); value references as there. -->
<fmiModelDescription fmiVersion="2.0" modelName="stair" guid="{vmsim-test-fmu-stair-fmi2}"
    description="A counter, 1 from t = 0, growing by 1 at every whole second (time events)" generationTool="vmsim tests (hand-written)"
    numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="stair"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
    <Category name="logEvents" description="the counter's steps (with debug logging)"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="counter" valueReference="1" description="1 + the whole seconds since the start" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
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
