<?xml version="1.0" encoding="UTF-8"?>
<!-- A ball bouncing with restitution e until it rests (../bouncing_ball/bouncing_ball.c); value references as there. -->
<fmiModelDescription fmiVersion="3.0" modelName="bouncing_ball3" instantiationToken="{vmsim-test-fmu-bouncing_ball-fmi3}"
    description="A ball dropped from h0, bouncing with restitution e until it rests" generationTool="vmsim tests (hand-written)">
  <ModelExchange modelIdentifier="bouncing_ball3"/>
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
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="h" valueReference="1" description="height above the ground" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="1"/>
    <Float64 name="v" valueReference="3" description="vertical speed, up" causality="output" variability="continuous" initial="exact" unit="m/s" start="0"/>
    <Float64 name="der(v)" valueReference="4" causality="local" variability="continuous" initial="calculated" unit="m/s^2" derivative="3"/>
    <Float64 name="g" valueReference="5" description="gravity" causality="parameter" variability="fixed" unit="m/s^2" start="9.81" min="0"/>
    <Float64 name="e" valueReference="6" description="restitution: speed after an impact over the speed before" causality="parameter" variability="tunable" start="0.7" min="0" max="1"/>
    <Float64 name="h0" valueReference="7" description="height at the start" causality="parameter" variability="fixed" unit="m" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1"/>
    <Output valueReference="3" dependencies="3"/>
    <ContinuousStateDerivative valueReference="2" dependencies="3"/>
    <ContinuousStateDerivative valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies="7"/>
    <InitialUnknown valueReference="2" dependencies="3"/>
    <InitialUnknown valueReference="4" dependencies="5"/>
    <EventIndicator valueReference="1" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>
