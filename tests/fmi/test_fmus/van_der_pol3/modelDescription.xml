<?xml version="1.0" encoding="UTF-8"?>
<!-- The van der Pol oscillator (../van_der_pol/van_der_pol.c); value references as there. Dimensionless: no units. -->
<fmiModelDescription fmiVersion="3.0" modelName="van_der_pol3" instantiationToken="{vmsim-test-fmu-van_der_pol-fmi3}"
    description="The van der Pol oscillator x0' = x1, x1' = mu (1 - x0^2) x1 - x0" generationTool="vmsim tests (hand-written)">
  <ModelExchange modelIdentifier="van_der_pol3"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
  </LogCategories>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="x0" valueReference="1" causality="output" variability="continuous" initial="exact" start="2"/>
    <Float64 name="der(x0)" valueReference="2" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="1"/>
    <Float64 name="x1" valueReference="3" causality="output" variability="continuous" initial="exact" start="0"/>
    <Float64 name="der(x1)" valueReference="4" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="3"/>
    <Float64 name="mu" valueReference="5" description="strength of the damping" causality="parameter" variability="tunable" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1"/>
    <Output valueReference="3" dependencies="3"/>
    <ContinuousStateDerivative valueReference="2" dependencies="3"/>
    <ContinuousStateDerivative valueReference="4" dependencies="1 3"/>
    <InitialUnknown valueReference="2" dependencies="3"/>
    <InitialUnknown valueReference="4" dependencies="1 3 5"/>
  </ModelStructure>
</fmiModelDescription>
