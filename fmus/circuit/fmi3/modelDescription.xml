<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BrakeCircuit" instantiationToken="{4ae6fa38-a720-60dd-99f8-4401bb70444c}" description="Brake circuit behind the protection valve: a reservoir behind a pipe orifice, a brake chamber behind a brake valve, a leak; pressure-driven flows, integrated by a stiff Rosenbrock solver" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="BrakeCircuit" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="mbar" factor="0.01"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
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
    <Float64 name="p2" valueReference="0" description="pressure at the valve&apos;s output port (its p2)" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    <Float64 name="T2" valueReference="1" description="temperature of the air the valve delivers (its T2)" causality="input" variability="continuous" unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    <Float64 name="brakeDemand" valueReference="2" description="brake valve position: 1 applies (reservoir to brake chamber), 0 releases (brake chamber to environment)" causality="input" variability="continuous" min="0.0" max="1.0" nominal="1.0" start="0.0"/>
    <Float64 name="sigmaS" valueReference="3" description="flow from the valve&apos;s output chamber into the circuit (&lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="TS" valueReference="4" description="temperature of back-flow from the circuit into the valve" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="pReservoir" valueReference="5" description="reservoir pressure, where the limiter&apos;s sensor sits" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="pBrake" valueReference="6" description="brake chamber pressure" causality="output" variability="continuous" initial="calculated" unit="Pa" displayUnit="bar"/>
    <Float64 name="mTaken" valueReference="7" description="mass taken from the valve since the start (the integral of sigmaS)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="mVented" valueReference="8" description="mass vented by the brake valve and leaked since the start: the circuit&apos;s air changes by mTaken - mVented" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="sigmaSStep" valueReference="9" description="the flow to hand the valve for the next communication step in an explicit coupling: what the circuit expects to take from the valve over it, plus the air it took and has not yet been given (with VPort = 0: the mean of sigmaS over the last step)" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="VReservoir" valueReference="10" description="circuit reservoir volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0.0001" start="0.02"/>
    <Float64 name="VBrake" valueReference="11" description="brake chamber volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-5" start="0.001"/>
    <Float64 name="dPipe" valueReference="12" description="diameter of the pipe orifice between the valve&apos;s output port and the reservoir" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" start="0.008"/>
    <Float64 name="dBrakeValve" valueReference="13" description="diameter of the brake valve&apos;s ports (apply and vent)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" start="0.005"/>
    <Float64 name="dLeak" valueReference="14" description="diameter of a leak from the reservoir to the environment (0 = none)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.0"/>
    <Float64 name="alpha" valueReference="15" description="contraction coefficient of every orifice" causality="parameter" variability="fixed" initial="exact" min="0.01" start="0.8"/>
    <Float64 name="TCircuit" valueReference="16" description="temperature of the air in the circuit" causality="parameter" variability="fixed" initial="exact" unit="K" min="100.0" start="293.0"/>
    <Float64 name="pEnv" valueReference="17" description="environment pressure" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="1000.0" start="100000.0"/>
    <Float64 name="dpLam" valueReference="18" description="pressure difference below which orifice flow blends to laminar" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="1.0" start="200.0"/>
    <Float64 name="pReservoirStart" valueReference="19" description="reservoir pressure at the start" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="10000.0" start="600000.0"/>
    <Float64 name="pBrakeStart" valueReference="20" description="brake chamber pressure at the start" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="10000.0" start="100000.0"/>
    <Float64 name="brakePeriod" valueReference="21" description="period of scheduled brake applications (0 = none: brakeDemand alone)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.0"/>
    <Float64 name="brakeDuration" valueReference="22" description="length of each scheduled brake application" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="1.0"/>
    <Float64 name="brakeFirst" valueReference="23" description="time of the first scheduled brake application" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="5.0"/>
    <Float64 name="VPort" valueReference="24" description="volume of the chamber that feeds the port (the valve&apos;s output chamber, its V2): over each communication step the circuit draws the pipe&apos;s flow from a chamber of this volume, as the valve&apos;s chamber gives it, and hands the valve in sigmaSStep what it will take over the next step, which keeps an explicit coupling from ringing (0: the port is a pressure source held over the step; valvePort = 1 only)" causality="parameter" variability="fixed" initial="exact" unit="m3" min="0.0" start="0.001"/>
    <Int32 name="valvePort" valueReference="25" description="how the valve is connected (structural): 1 = by flow (input p2, output sigmaSStep; the circuit holds the pipe), 2 = by pressure (input sigmaValve, the valve&apos;s mean flow over the step, output pReservoir; the valve holds the line, its circuitPort = 2)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="sigmaValve" valueReference="26" description="with valvePort = 2: the flow the valve gives the circuit, as its mean over the step (connect the valve&apos;s sigmaCircuitStep: the circuit then receives exactly the air that left the valve); &lt; 0: back-flow" causality="input" variability="continuous" unit="kg/s" nominal="0.01" start="0.0"/>
    <Float64 name="tLeak" valueReference="27" description="time at which the leak (dLeak) opens, a broken line: from the first communication point at or after it, the leak stays open to the end (0: open from the start)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.0"/>
    <Int32 name="solverSteps" valueReference="29" description="accepted steps of the internal solver so far (every integration: with VPort &gt; 0 a communication step integrates twice, the step and the one ahead)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="solverRejected" valueReference="30" description="rejected step attempts of the internal solver so far" causality="local" variability="discrete" initial="calculated"/>
    <Boolean name="realTime" valueReference="28" description="bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep integrates in ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, twice with VPort &gt; 0 (the step and the one ahead); false = the error-controlled solver at the experiment&apos;s tolerance" causality="parameter" variability="fixed" initial="exact" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="0 1" dependenciesKind="dependent dependent"/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
  </ModelStructure>
</fmiModelDescription>
