<?xml version="1.0" encoding="UTF-8"?>
<!-- A ball bouncing with restitution e until it rests (bouncing_ball.c); value references as there. -->
<fmiModelDescription fmiVersion="2.0" modelName="bouncing_ball" guid="{vmsim-test-fmu-bouncing_ball-fmi2}"
    description="A ball dropped from h0, bouncing with restitution e until it rests" generationTool="vmsim tests (hand-written)"
    numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="bouncing_ball"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s^2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
    <Category name="logEvents" description="impacts (with debug logging)"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="h" valueReference="1" description="height above the ground" causality="output" variability="continuous" initial="calculated"><Real unit="m"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated"><Real unit="m/s" derivative="2"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="v" valueReference="3" description="vertical speed, up" causality="output" variability="continuous" initial="exact"><Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="der(v)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real unit="m/s^2" derivative="4"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="g" valueReference="5" description="gravity" causality="parameter" variability="fixed" initial="exact"><Real unit="m/s^2" start="9.81" min="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="e" valueReference="6" description="restitution: speed after an impact over the speed before" causality="parameter" variability="tunable" initial="exact"><Real start="0.7" min="0" max="1"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="h0" valueReference="7" description="height at the start" causality="parameter" variability="fixed" initial="exact"><Real unit="m" start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="2"/>
      <Unknown index="4" dependencies="4"/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies=""/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies="8"/>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
