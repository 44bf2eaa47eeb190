<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FirstOrderLag" guid="{9c2d1e75-7c56-28ac-6175-b034c6283f10}" description="First-order lag T dy/dt = K u - y, exact over each communication step" author="FMI shell developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FirstOrderLag" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="LagInitialization" description="where the lag&apos;s output starts">
      <Enumeration>
        <Item name="startValue" value="1" description="from the start value of y"/>
        <Item name="steadyState" value="2" description="at rest with the input at the start: y = K u"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStep" description="each step&apos;s input and output"/>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6" stepSize="1e-2"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" description="input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y" valueReference="1" description="output (state)" causality="output" variability="continuous" initial="exact">
      <Real nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="K" valueReference="2" description="gain" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="T" valueReference="3" description="time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="hold" valueReference="4" description="true: the output holds its value over the steps, whatever the input" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="initialization" valueReference="5" description="where the output starts" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="LagInitialization" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
