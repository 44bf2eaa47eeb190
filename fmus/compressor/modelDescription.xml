<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Compressor" guid="{c258b3fa-e344-e051-3c10-315b313eb284}" description="Lumped single-cylinder reciprocating air compressor of a truck air-brake system, with clearance re-expansion, polytropic compression and a governor with unloader" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Compressor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <!-- index 1 -->
    <ScalarVariable name="pDelivery" valueReference="0" description="delivery pressure (the valve&apos;s input chamber, p1)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="speed" valueReference="1" description="crankshaft speed (engine-driven)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" nominal="100.0" start="157.07963267948966"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="sigmaC" valueReference="2" description="delivered mass flow (0 while unloaded)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="TC" valueReference="3" description="temperature of the delivered air at the valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="unloaded" valueReference="4" description="governor state: 1 = unloaded (no delivery), 0 = loaded" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="mDelivered" valueReference="5" description="mass delivered since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="sweptVolume" valueReference="10" description="swept volume of the cylinder" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-6" start="0.00036"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="clearanceRatio" valueReference="11" description="clearance volume over swept volume" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="polytropicExponent" valueReference="12" description="exponent of compression and re-expansion" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="1.4" start="1.3"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="fillFactor" valueReference="13" description="delivered over ideal mass per stroke: valve losses, suction heating, leakage" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="1.0" start="0.85"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="pSuction" valueReference="14" description="suction pressure (the air filter&apos;s outlet)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="TSuction" valueReference="15" description="suction temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="100.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="lineCooling" valueReference="16" description="fraction of the compression&apos;s temperature rise the delivery line removes" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="pCutOut" valueReference="17" description="delivery pressure at which the governor unloads the compressor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000.0" start="1250000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="pCutIn" valueReference="18" description="delivery pressure at which the governor loads it again" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="100000.0" start="1100000.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="4" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
