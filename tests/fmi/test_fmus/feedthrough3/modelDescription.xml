<?xml version="1.0" encoding="UTF-8"?>
<!-- Direct feedthrough of every FMI 3.0 type (feedthrough3.c): inputs 1..12, their outputs 101..112, the
     parameters and their outputs from 200. Dimensionless: no units. -->
<fmiModelDescription fmiVersion="3.0" modelName="feedthrough3" instantiationToken="{vmsim-test-fmu-feedthrough-fmi3}"
    description="Each TYPE_out is TYPE_in as set now; a String and a Binary parameter with outputs of their own" generationTool="vmsim tests (hand-written)">
  <CoSimulation modelIdentifier="feedthrough3" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Level">
      <Item name="low" value="1"/>
      <Item name="medium" value="2"/>
      <Item name="high" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
  </LogCategories>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s"/>
    <Float32 name="Float32_in" valueReference="1" causality="input" variability="continuous" start="0"/>
    <Float64 name="Float64_in" valueReference="2" causality="input" variability="continuous" start="0"/>
    <Int8 name="Int8_in" valueReference="3" causality="input" variability="discrete" start="0"/>
    <UInt8 name="UInt8_in" valueReference="4" causality="input" variability="discrete" start="0"/>
    <Int16 name="Int16_in" valueReference="5" causality="input" variability="discrete" start="0"/>
    <UInt16 name="UInt16_in" valueReference="6" causality="input" variability="discrete" start="0"/>
    <Int32 name="Int32_in" valueReference="7" causality="input" variability="discrete" start="0"/>
    <UInt32 name="UInt32_in" valueReference="8" causality="input" variability="discrete" start="0"/>
    <Int64 name="Int64_in" valueReference="9" causality="input" variability="discrete" start="0"/>
    <UInt64 name="UInt64_in" valueReference="10" causality="input" variability="discrete" start="0"/>
    <Boolean name="Boolean_in" valueReference="11" causality="input" variability="discrete" start="false"/>
    <Enumeration name="Enumeration_in" valueReference="12" causality="input" variability="discrete" declaredType="Level" start="1"/>
    <Float32 name="Float32_out" valueReference="101" description="Float32_in" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="Float64_out" valueReference="102" description="Float64_in" causality="output" variability="continuous" initial="calculated"/>
    <Int8 name="Int8_out" valueReference="103" description="Int8_in" causality="output" variability="discrete" initial="calculated"/>
    <UInt8 name="UInt8_out" valueReference="104" description="UInt8_in" causality="output" variability="discrete" initial="calculated"/>
    <Int16 name="Int16_out" valueReference="105" description="Int16_in" causality="output" variability="discrete" initial="calculated"/>
    <UInt16 name="UInt16_out" valueReference="106" description="UInt16_in" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="Int32_out" valueReference="107" description="Int32_in" causality="output" variability="discrete" initial="calculated"/>
    <UInt32 name="UInt32_out" valueReference="108" description="UInt32_in" causality="output" variability="discrete" initial="calculated"/>
    <Int64 name="Int64_out" valueReference="109" description="Int64_in" causality="output" variability="discrete" initial="calculated"/>
    <UInt64 name="UInt64_out" valueReference="110" description="UInt64_in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="Boolean_out" valueReference="111" description="Boolean_in" causality="output" variability="discrete" initial="calculated"/>
    <Enumeration name="Enumeration_out" valueReference="112" description="Enumeration_in" causality="output" variability="discrete" initial="calculated" declaredType="Level"/>
    <String name="label" valueReference="200" causality="parameter" variability="fixed"><Start value="vmsim"/></String>
    <Int32 name="label_length" valueReference="201" description="the characters of label" causality="output" variability="discrete" initial="calculated"/>
    <Binary name="blob" valueReference="202" causality="parameter" variability="fixed" maxSize="256"><Start value="0102ff"/></Binary>
    <Int32 name="blob_size" valueReference="203" description="the bytes of blob" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="blob_sum" valueReference="204" description="the sum of the bytes of blob" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="101" dependencies="1"/>
    <Output valueReference="102" dependencies="2"/>
    <Output valueReference="103" dependencies="3"/>
    <Output valueReference="104" dependencies="4"/>
    <Output valueReference="105" dependencies="5"/>
    <Output valueReference="106" dependencies="6"/>
    <Output valueReference="107" dependencies="7"/>
    <Output valueReference="108" dependencies="8"/>
    <Output valueReference="109" dependencies="9"/>
    <Output valueReference="110" dependencies="10"/>
    <Output valueReference="111" dependencies="11"/>
    <Output valueReference="112" dependencies="12"/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <InitialUnknown valueReference="101" dependencies="1"/>
    <InitialUnknown valueReference="102" dependencies="2"/>
    <InitialUnknown valueReference="103" dependencies="3"/>
    <InitialUnknown valueReference="104" dependencies="4"/>
    <InitialUnknown valueReference="105" dependencies="5"/>
    <InitialUnknown valueReference="106" dependencies="6"/>
    <InitialUnknown valueReference="107" dependencies="7"/>
    <InitialUnknown valueReference="108" dependencies="8"/>
    <InitialUnknown valueReference="109" dependencies="9"/>
    <InitialUnknown valueReference="110" dependencies="10"/>
    <InitialUnknown valueReference="111" dependencies="11"/>
    <InitialUnknown valueReference="112" dependencies="12"/>
    <InitialUnknown valueReference="201" dependencies="200"/>
    <InitialUnknown valueReference="203" dependencies="202"/>
    <InitialUnknown valueReference="204" dependencies="202"/>
  </ModelStructure>
</fmiModelDescription>
