<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="seed" instantiationToken="{seed-3}">
  <ModelExchange modelIdentifier="seed"/>
  <CoSimulation modelIdentifier="seed" hasEventMode="true"/>
  <TypeDefinitions><Float64Type name="Length" unit="m"/>
    <EnumerationType name="Mode"><Item name="a" value="1"/></EnumerationType></TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="h" valueReference="1" causality="output" start="1" declaredType="Length" min="-1" max="2"/>
    <Float64 name="der(h)" valueReference="2" derivative="1"/>
    <Float32 name="f" valueReference="3" causality="input" start="0.5"/>
    <Int8 name="i8" valueReference="4" causality="input" start="-3"/>
    <UInt64 name="u64" valueReference="5" causality="output"/>
    <Boolean name="b" valueReference="6" causality="input" start="false"/>
    <Enumeration name="m" valueReference="7" declaredType="Mode" causality="parameter" variability="tunable" start="1"/>
    <String name="s" valueReference="8" causality="parameter" variability="fixed"><Start value="vmsim"/></String>
    <Binary name="bin" valueReference="9" causality="parameter" variability="fixed"><Start value="0102ff"/></Binary>
  </ModelVariables>
  <ModelStructure><Output valueReference="1"/><Output valueReference="5"/><ContinuousStateDerivative valueReference="2"/><EventIndicator valueReference="1"/></ModelStructure>
</fmiModelDescription>
