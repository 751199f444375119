<?xml version="1.0" encoding="UTF-8"?>
<!-- The van der Pol oscillator (van_der_pol.c); value references as there. Dimensionless: no units. -->
<fmiModelDescription fmiVersion="2.0" modelName="van_der_pol" guid="{vmsim-test-fmu-van_der_pol-fmi2}"
    description="The van der Pol oscillator x0' = x1, x1' = mu (1 - x0^2) x1 - x0" generationTool="vmsim tests (hand-written)"
    numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="van_der_pol"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="x0" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="2"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="der(x0)" valueReference="2" causality="local" variability="continuous" initial="calculated"><Real unit="1/s" derivative="2"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x1" valueReference="3" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="der(x1)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real unit="1/s" derivative="4"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="mu" valueReference="5" description="strength of the damping" causality="parameter" variability="tunable" initial="exact"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="2"/>
      <Unknown index="4" dependencies="4"/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="2 4"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="4"/>
      <Unknown index="5" dependencies="2 4 6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
