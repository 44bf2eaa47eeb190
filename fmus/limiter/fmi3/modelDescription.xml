<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PressureLimiter" instantiationToken="{a53b715a-4bb4-a0fe-fa53-07bf3ab45ed3}" description="Electronic pressure limiter: a sampled on/off controller of the magnet valve voltage holding the circuit pressure within target +- band" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PressureLimiter" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="mbar" factor="0.01"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logSamples" description="each sample that switches U, with the pressure it read"/>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" tolerance="1e-6" stepSize="1e-2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000000" description="Simulation time: the FMU&apos;s clock" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pMeasured" valueReference="0" description="measured circuit pressure (the brake circuit reservoir), read at sample instants" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    <Float64 name="U" valueReference="1" description="magnet valve voltage: UOn (the valve shuts) or 0 (it lets air through), applied at sample instants, each the decision of the instant one period before" causality="output" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="samplePeriod" valueReference="2" description="sample period of the controller" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.01"/>
    <Float64 name="target" valueReference="3" description="target circuit pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="850000.0"/>
    <Float64 name="band" valueReference="4" description="half-width of the hysteresis band around the target" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="10000.0"/>
    <Float64 name="UOn" valueReference="5" description="voltage that energises the magnet valve" causality="parameter" variability="fixed" initial="exact" unit="V" min="0.0" start="24.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>
