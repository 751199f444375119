<?xml version="1.0" encoding="UTF-8"?>
<!-- Direct feedthrough of every FMI 2.0 type (feedthrough.c); value references as there. Dimensionless: no units. -->
<fmiModelDescription fmiVersion="2.0" modelName="feedthrough" guid="{vmsim-test-fmu-feedthrough-fmi2}"
    description="Each output is its input as set now; a gain and a String parameter with outputs of their own" generationTool="vmsim tests (hand-written)">
  <CoSimulation modelIdentifier="feedthrough" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Level">
      <Enumeration>
        <Item name="low" value="1"/>
        <Item name="medium" value="2"/>
        <Item name="high" value="3"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong calls, bad values"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="real_in" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="int_in" valueReference="2" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="bool_in" valueReference="3" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="enum_in" valueReference="4" causality="input" variability="discrete"><Enumeration declaredType="Level" start="1"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="real_out" valueReference="5" description="real_in" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="int_out" valueReference="6" description="int_in" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="bool_out" valueReference="7" description="bool_in" causality="output" variability="discrete" initial="calculated"><Boolean/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="enum_out" valueReference="8" description="enum_in" causality="output" variability="discrete" initial="calculated"><Enumeration declaredType="Level"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="gain" valueReference="9" causality="parameter" variability="tunable" initial="exact"><Real start="1"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="real_gain_out" valueReference="10" description="gain * real_in" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="label" valueReference="11" causality="parameter" variability="fixed" initial="exact"><String start="vmsim"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="label_length" valueReference="12" description="the characters of label" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="2"/>
      <Unknown index="7" dependencies="3"/>
      <Unknown index="8" dependencies="4"/>
      <Unknown index="9" dependencies="5"/>
      <Unknown index="11" dependencies="2"/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="2"/>
      <Unknown index="7" dependencies="3"/>
      <Unknown index="8" dependencies="4"/>
      <Unknown index="9" dependencies="5"/>
      <Unknown index="11" dependencies="2 10"/>
      <Unknown index="13" dependencies="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
