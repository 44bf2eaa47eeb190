<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Compressor" instantiationToken="{c258b3fa-e344-e051-3c10-315b313eb284}" description="Lumped single-cylinder reciprocating air compressor of a truck air-brake system, with clearance re-expansion, polytropic compression and a governor with unloader" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Compressor" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="mbar" factor="0.01"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.54929658551372"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" tolerance="1e-6" stepSize="1e-2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000000" description="Simulation time: the FMU&apos;s clock" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pDelivery" valueReference="0" description="delivery pressure (the valve&apos;s input chamber, p1)" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    <Float64 name="speed" valueReference="1" description="crankshaft speed (engine-driven)" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" min="0.0" nominal="100.0" start="157.07963267948966"/>
    <Float64 name="sigmaC" valueReference="2" description="delivered mass flow (0 while unloaded)" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="TC" valueReference="3" description="temperature of the delivered air at the valve" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Int32 name="unloaded" valueReference="4" description="governor state: 1 = unloaded (no delivery), 0 = loaded" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="mDelivered" valueReference="5" description="mass delivered since the start" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="sweptVolume" valueReference="10" description="swept volume of the cylinder" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-6" start="0.00036"/>
    <Float64 name="clearanceRatio" valueReference="11" description="clearance volume over swept volume" causality="parameter" variability="fixed" initial="exact" min="0.0" max="0.5" start="0.05"/>
    <Float64 name="polytropicExponent" valueReference="12" description="exponent of compression and re-expansion" causality="parameter" variability="fixed" initial="exact" min="1.0" max="1.4" start="1.3"/>
    <Float64 name="fillFactor" valueReference="13" description="delivered over ideal mass per stroke: valve losses, suction heating, leakage" causality="parameter" variability="fixed" initial="exact" min="0.01" max="1.0" start="0.85"/>
    <Float64 name="pSuction" valueReference="14" description="suction pressure (the air filter&apos;s outlet)" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="1000.0" start="100000.0"/>
    <Float64 name="TSuction" valueReference="15" description="suction temperature" causality="parameter" variability="fixed" initial="exact" unit="K" min="100.0" start="293.0"/>
    <Float64 name="lineCooling" valueReference="16" description="fraction of the compression&apos;s temperature rise the delivery line removes" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.7"/>
    <Float64 name="pCutOut" valueReference="17" description="delivery pressure at which the governor unloads the compressor" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000.0" start="1250000.0"/>
    <Float64 name="pCutIn" valueReference="18" description="delivery pressure at which the governor loads it again" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="100000.0" start="1100000.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="0 1" dependenciesKind="dependent dependent"/>
    <Output valueReference="3" dependencies="0" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
