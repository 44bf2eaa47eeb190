<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FirstOrderLag" instantiationToken="{9c2d1e75-7c56-28ac-6175-b034c6283f10}" description="First-order lag T dy/dt = K u - y, exact over each communication step" author="FMI shell developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="FirstOrderLag" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="LagInitialization" description="where the lag&apos;s output starts">
      <Item name="startValue" value="1" description="from the start value of y"/>
      <Item name="steadyState" value="2" description="at rest with the input at the start: y = K u"/>
    </EnumerationType>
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
    <Float64 name="time" valueReference="1000000000" description="Simulation time: the FMU&apos;s clock" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="u" valueReference="0" description="input" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="y" valueReference="1" description="output (state)" causality="output" variability="continuous" initial="exact" nominal="1.0" start="0.0"/>
    <Float64 name="K" valueReference="2" description="gain" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Float64 name="T" valueReference="3" description="time constant" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.1"/>
    <Boolean name="hold" valueReference="4" description="true: the output holds its value over the steps, whatever the input" causality="input" variability="discrete" start="false"/>
    <Enumeration name="initialization" valueReference="5" description="where the output starts" causality="parameter" variability="fixed" initial="exact" declaredType="LagInitialization" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
