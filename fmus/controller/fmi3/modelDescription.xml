<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PressureController" instantiationToken="{74796a3b-350d-87af-2b07-c41ad95a57d4}" description="Pressure controller of a circuit without a reservoir, designed from the protection valve model: pulses of the magnet valve sized from what one release admits, the dead time learnt online" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PressureController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logSamples" description="each sample that switches U, with the pressures it read and the shift learnt"/>
    <Category name="logIsolation" description="the sample at which the leak watch declares the circuit broken, and why"/>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" tolerance="1e-6" stepSize="1e-2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000000" description="Simulation time: the FMU&apos;s clock" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="pMeasured" valueReference="0" description="measured circuit pressure, read at sample instants" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    <Float64 name="pSupply" valueReference="1" description="measured supply pressure (the protection valve&apos;s input chamber), read at sample instants" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    <Float64 name="U" valueReference="2" description="magnet valve voltage: UOn (the valve shuts) or 0 (it may open), applied at sample instants, each the decision of the instant one period before" causality="output" variability="discrete" initial="calculated" unit="V"/>
    <Float64 name="deadTimeShift" valueReference="3" description="how much longer this valve&apos;s dead time is than the model&apos;s, learnt from the pulses (negative: shorter)" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="samplePeriod" valueReference="4" description="sample period of the controller" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="0.05" start="0.01"/>
    <Float64 name="target" valueReference="5" description="target circuit pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="200000.0" max="1200000.0" start="850000.0"/>
    <Float64 name="UOn" valueReference="6" description="voltage that energises the magnet valve" causality="parameter" variability="fixed" initial="exact" unit="V" min="0.0" start="24.0"/>
    <Float64 name="trigger" valueReference="7" description="a pulse starts once the circuit pressure is this far below the target" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="15000.0"/>
    <Float64 name="ceiling" valueReference="8" description="a pulse is sized to land at most this far above the target" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="30000.0"/>
    <Float64 name="rescue" valueReference="9" description="below target - rescue, once the target was reached, the smallest pulse that admits anything is taken even where it may land above the ceiling" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="45000.0"/>
    <Float64 name="useful" valueReference="10" description="a pulse whose rise by the table is less than this admits nothing worth it" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="500.0"/>
    <Float64 name="settle" valueReference="11" description="time from the end of a pulse until its rise is read and learnt from" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="0.12"/>
    <Float64 name="gain" valueReference="12" description="how far one pulse&apos;s lesson moves the learnt shift of the dead time" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1.0" start="0.5"/>
    <Float64 name="maxShift" valueReference="13" description="the learnt shift of the dead time stays within +- this" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="0.05" start="0.012"/>
    <Float64 name="circuitVolume" valueReference="14" description="volume of the circuit the controller fills (the table is for 1.5 L and scales with it)" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-5" max="1.0" start="0.0015"/>
    <Float64 name="longestPulse" valueReference="15" description="the longest pulse" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.08"/>
    <Boolean name="isolate" valueReference="16" description="watch for a broken circuit: a fall faster than leakRate with the valve shut (or held open on a low supply) and no consumption signalled holds the valve shut for up to leakTest; a fall still going on then declares the circuit broken and its valve stays shut to the end (false: never)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="leakRate" valueReference="17" description="a fall of the circuit pressure faster than this is tested as a possible leak" causality="parameter" variability="fixed" initial="exact" unit="Pa/s" start="20000.0"/>
    <Float64 name="leakTest" valueReference="18" description="how long a fall may go on, the valve held shut, before the circuit is declared broken: longer than a brake application&apos;s or a consumer&apos;s draw" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10.0" start="1.0"/>
    <Boolean name="consumption" valueReference="19" description="a consumption of the circuit is signalled (a brake application, a consumer switched on): the leak watch is suspended while it is" causality="input" variability="discrete" start="false"/>
    <Boolean name="isolated" valueReference="20" description="the circuit has been declared broken and its valve is held shut (true) to the end" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="leakTests" valueReference="21" description="leak tests started so far: falls faster than leakRate that held the valve shut" causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="longestLeakTest" valueReference="22" description="how long the longest leak test that ended without declaring the circuit broken lasted (a brake application&apos;s or a draw&apos;s fall); against leakTest, the margin to a false alarm" causality="local" variability="continuous" initial="calculated" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="20"/>
  </ModelStructure>
</fmiModelDescription>
