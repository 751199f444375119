<?xml version="1.0" encoding="UTF-8"?>
<!-- A counter stepped by time events at t = 1, 2, 3 ... s (../stair/stair.c); value references as there. -->
<fmiModelDescription fmiVersion="3.0" modelName="stair3" instantiationToken="{vmsim-test-fmu-stair-fmi3}"
    description="A counter, 1 from t = 0, growing by 1 at every whole second (time events)" generationTool="vmsim tests (hand-written)">
  <ModelExchange modelIdentifier="stair3"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
    <Category name="logEvents" description="the counter's steps (with debug logging)"/>
  </LogCategories>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Int32 name="counter" valueReference="1" description="1 + the whole seconds since the start" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
