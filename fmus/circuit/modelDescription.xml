<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BrakeCircuit" guid="{4ae6fa38-a720-60dd-99f8-4401bb70444c}" description="Brake circuit behind the protection valve: a reservoir behind a pipe orifice, a brake chamber behind a brake valve, a leak; pressure-driven flows, integrated by a stiff Rosenbrock solver" author="Companion FMU developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="BrakeCircuit" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <ScalarVariable name="p2" valueReference="0" description="pressure at the valve&apos;s output port (its p2)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="0.0" nominal="100000.0" start="600000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="T2" valueReference="1" description="temperature of the air the valve delivers (its T2)" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="brakeDemand" valueReference="2" description="brake valve position: 1 applies (reservoir to brake chamber), 0 releases (brake chamber to environment)" causality="input" variability="continuous">
      <Real min="0.0" max="1.0" nominal="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="sigmaS" valueReference="3" description="flow from the valve&apos;s output chamber into the circuit (&lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="TS" valueReference="4" description="temperature of back-flow from the circuit into the valve" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="pReservoir" valueReference="5" description="reservoir pressure, where the limiter&apos;s sensor sits" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="pBrake" valueReference="6" description="brake chamber pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="mTaken" valueReference="7" description="mass taken from the valve since the start (the integral of sigmaS)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="mVented" valueReference="8" description="mass vented by the brake valve and leaked since the start: the circuit&apos;s air changes by mTaken - mVented" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="sigmaSStep" valueReference="9" description="the flow to hand the valve for the next communication step in an explicit coupling: what the circuit expects to take from the valve over it, plus the air it took and has not yet been given (with VPort = 0: the mean of sigmaS over the last step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="VReservoir" valueReference="10" description="circuit reservoir volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0.0001" start="0.02"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="VBrake" valueReference="11" description="brake chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-5" start="0.001"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="dPipe" valueReference="12" description="diameter of the pipe orifice between the valve&apos;s output port and the reservoir" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" start="0.008"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="dBrakeValve" valueReference="13" description="diameter of the brake valve&apos;s ports (apply and vent)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" start="0.005"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dLeak" valueReference="14" description="diameter of a leak from the reservoir to the environment (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="alpha" valueReference="15" description="contraction coefficient of every orifice" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" start="0.8"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="TCircuit" valueReference="16" description="temperature of the air in the circuit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="100.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pEnv" valueReference="17" description="environment pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="dpLam" valueReference="18" description="pressure difference below which orifice flow blends to laminar" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="pReservoirStart" valueReference="19" description="reservoir pressure at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000.0" start="600000.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="pBrakeStart" valueReference="20" description="brake chamber pressure at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="brakePeriod" valueReference="21" description="period of scheduled brake applications (0 = none: brakeDemand alone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="brakeDuration" valueReference="22" description="length of each scheduled brake application" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="brakeFirst" valueReference="23" description="time of the first scheduled brake application" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="VPort" valueReference="24" description="volume of the chamber that feeds the port (the valve&apos;s output chamber, its V2): over each communication step the circuit draws the pipe&apos;s flow from a chamber of this volume, as the valve&apos;s chamber gives it, and hands the valve in sigmaSStep what it will take over the next step, which keeps an explicit coupling from ringing (0: the port is a pressure source held over the step; valvePort = 1 only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="0.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="valvePort" valueReference="25" description="how the valve is connected (structural): 1 = by flow (input p2, output sigmaSStep; the circuit holds the pipe), 2 = by pressure (input sigmaValve, the valve&apos;s mean flow over the step, output pReservoir; the valve holds the line, its circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="sigmaValve" valueReference="26" description="with valvePort = 2: the flow the valve gives the circuit, as its mean over the step (connect the valve&apos;s sigmaCircuitStep: the circuit then receives exactly the air that left the valve); &lt; 0: back-flow" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="tLeak" valueReference="27" description="time at which the leak (dLeak) opens, a broken line: from the first communication point at or after it, the leak stays open to the end (0: open from the start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="solverSteps" valueReference="29" description="accepted steps of the internal solver so far (every integration: with VPort &gt; 0 a communication step integrates twice, the step and the one ahead)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="solverRejected" valueReference="30" description="rejected step attempts of the internal solver so far" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="realTime" valueReference="28" description="bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep integrates in ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, twice with VPort &gt; 0 (the step and the one ahead); false = the error-controlled solver at the experiment&apos;s tolerance" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
