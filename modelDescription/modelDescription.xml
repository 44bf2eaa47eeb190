<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ProtectionValve" guid="{c8a14379-844a-f3ad-19b1-340ff889eadb}" description="Electronically actuated single protection valve of a truck air-brake system: lumped hybrid model with its magnet valve (34 hybrid states), integrated by an internal stiff Rosenbrock solver with located events" author="Protection valve FMU developers" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="ProtectionValve" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ProtectionValve" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="mbar" factor="0.01"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
      <DisplayUnit name="um" factor="1000000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="A/s">
      <BaseUnit s="-1" A="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="A/(V.s)">
      <BaseUnit kg="-1" m="-2" s="2" A="2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="each hybrid-state change by name, with its time"/>
    <Category name="logSolver" description="solver statistics per fmi2DoStep"/>
    <Category name="logStatusWarning" description="calls that returned Warning"/>
    <Category name="logStatusDiscard" description="calls that returned Discard"/>
    <Category name="logStatusError" description="calls that returned Error"/>
    <Category name="logStatusFatal" description="calls that returned Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" tolerance="1e-6" stepSize="1e-3"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="sigmaC" valueReference="20" description="compressor flow into the input chamber (&gt;= 0, assumption A6)" causality="input" variability="continuous">
      <Real unit="kg/s" min="0.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="TC" valueReference="21" description="temperature of the compressor flow" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="sigmaS" valueReference="22" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="TS" valueReference="23" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Tenv" valueReference="24" description="environment temperature" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="penv" valueReference="25" description="environment pressure" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="pCircuit" valueReference="19" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="U" valueReference="26" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="m1" valueReference="1" description="gas mass in the input chamber; at the start p1*V1/(R*T1_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p1" valueReference="2" description="input chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="710000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="m2" valueReference="3" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="p2" valueReference="4" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="m3" valueReference="5" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="p3" valueReference="6" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="xPV" valueReference="7" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="vPV" valueReference="8" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="xMV" valueReference="9" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vMV" valueReference="10" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="I" valueReference="11" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="der(m1)" valueReference="27" description="time derivative of m1 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="9"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="der(p1)" valueReference="28" description="time derivative of p1 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="10"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="der(m2)" valueReference="29" description="time derivative of m2 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="11"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="der(p2)" valueReference="30" description="time derivative of p2 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="12"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(m3)" valueReference="31" description="time derivative of m3 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="13"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="der(p3)" valueReference="32" description="time derivative of p3 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="14"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="der(xPV)" valueReference="33" description="time derivative of xPV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="15"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="der(vPV)" valueReference="34" description="time derivative of vPV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="16"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="der(xMV)" valueReference="35" description="time derivative of xMV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="17"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="der(vMV)" valueReference="36" description="time derivative of vMV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="18"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="der(I)" valueReference="37" description="time derivative of I (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="A/s" derivative="19"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="T1" valueReference="40" description="input chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="T2" valueReference="41" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="T3" valueReference="42" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="sigmaPV" valueReference="43" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="sigmaMVin" valueReference="44" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="sigmaMVexh" valueReference="45" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="sigmaLeak" valueReference="46" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="sPV" valueReference="47" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sigmaCircuit" valueReference="48" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="phi" valueReference="60" description="cone pitch angle of the pressure distribution (22)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="db" valueReference="61" description="boundary diameter between the p1 and p2 surfaces of the piston" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="F_PV1" valueReference="62" description="force of the input pressure on the piston&apos;s ring surface (23)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="F_PV2" valueReference="63" description="force of the output pressure on the piston&apos;s inner surface (24)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="F_PVlim" valueReference="64" description="stroke limiter force on the piston (1)-(3)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="F_MVlim" valueReference="65" description="stroke limiter force on the magnet valve body" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="F_mag" valueReference="66" description="magnetic force on the magnet valve body, pulling the air gap shut" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="A_PV" valueReference="67" description="streaming cross-section of the protection valve (25)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="A_MVin" valueReference="68" description="magnet valve inlet cross-section" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="A_MVexh" valueReference="69" description="magnet valve exhaust cross-section" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="R_sum" valueReference="70" description="total magnetic resistance of the solenoid circuit (30)" causality="local" variability="continuous" initial="calculated">
      <Real unit="A/(V.s)"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="L" valueReference="71" description="solenoid inductance N^2/R_sum (20)" causality="local" variability="continuous" initial="calculated">
      <Real unit="H"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="mSupply" valueReference="90" description="mass into the input chamber through the supply port (sigmaC) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="mCircuit" valueReference="91" description="mass out of the output chamber into the brake circuit since the start (sigmaS by flow, the line&apos;s flow sigmaCircuit by pressure): the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="mExhaust" valueReference="92" description="mass out of the control chamber through the magnet valve&apos;s exhaust (sigmaMVexh) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="mLeak" valueReference="93" description="mass out of the output chamber through the leak (sigmaLeak) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="sigmaCircuitStep" valueReference="97" description="mean flow into the brake circuit over the last communication step (the change of mCircuit over the step, divided by it; 0 before the first step; the current sigmaCircuit in model exchange): hand it to a circuit model by flow, and it receives exactly the air that left the valve, a step late with a Jacobi-type master" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="sigmaCircuitNext" valueReference="98" description="flow to hand the brake circuit for the next communication step, fixed at the end of the last one: the port&apos;s flow then plus the air the circuit has been handed too little so far through this output (mCircuit less the integral of this output over the steps taken, spread over a step as long as the last), so that a circuit fed by it receives exactly the valve&apos;s air, less one step&apos;s forecast error in transit, without lagging a step behind as sigmaCircuitStep does (model exchange: sigmaCircuit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(mSupply)" valueReference="86" description="time derivative of mSupply: the flow sigmaC" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="52"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="der(mCircuit)" valueReference="87" description="time derivative of mCircuit: the flow sigmaCircuit" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="53"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(mExhaust)" valueReference="88" description="time derivative of mExhaust: the flow sigmaMVexh" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="54"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="der(mLeak)" valueReference="89" description="time derivative of mLeak: the flow sigmaLeak" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="55"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="p1Start" valueReference="94" description="start value of p1, as a parameter: the same value as p1&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="710000.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="p2Start" valueReference="95" description="start value of p2, as a parameter: the same value as p2&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="p3Start" valueReference="96" description="start value of p3, as a parameter: the same value as p3&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="a1" valueReference="100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="a2" valueReference="101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="A1" valueReference="102" description="heat-transfer surface of the input chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="A2" valueReference="103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="A3" valueReference="104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="alphaMV" valueReference="105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="alphaPV" valueReference="106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="cMV" valueReference="107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="cMVlim" valueReference="108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="cPV" valueReference="109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="cPVlim" valueReference="110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="d1" valueReference="111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="d2" valueReference="112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="dMB" valueReference="113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="dMVin" valueReference="114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="dMVexh" valueReference="115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="k1" valueReference="116" description="heat transfer coefficient of the input chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="k2" valueReference="117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="k3" valueReference="118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="kMV" valueReference="119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="kPV" valueReference="120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="kappa" valueReference="121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="mMV" valueReference="122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="mPV" valueReference="123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="N" valueReference="124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="Rel" valueReference="125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="RMB" valueReference="126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="RMC1" valueReference="127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="RMF" valueReference="128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="RMP" valueReference="129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="R" valueReference="130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="V1" valueReference="131" description="input chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="V2" valueReference="132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="V3" valueReference="133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="x0MV" valueReference="134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="xMVmax" valueReference="135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="x0PV" valueReference="136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="xPVmax" valueReference="137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="alphaS" valueReference="138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="dS" valueReference="139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="dpLam" valueReference="140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="T1_0" valueReference="141" description="input chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="T2_0" valueReference="142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="T3_0" valueReference="143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="circuitPort" valueReference="144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="dLine" valueReference="145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="alphaLine" valueReference="146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="zetaPVlim" valueReference="147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="zetaMVlim" valueReference="148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="solverSteps" valueReference="200" description="accepted steps of the internal solver so far (all work, including steps past a communication point that a later input change discarded)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="solverRejected" valueReference="201" description="rejected step attempts of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="solverEvents" valueReference="202" description="located hybrid events (switching-surface crossings) so far that stand: an event past a communication point that an input change there undid is not counted" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="solverRhs" valueReference="203" description="right-hand side evaluations of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="solverJacobians" valueReference="204" description="Jacobian evaluations of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="hybrid.energy1" valueReference="220" description="active hybrid state of energy, chamber 1: 0 = PV flow forward, MV inlet forward; 1 = PV flow forward, MV inlet back; 2 = PV flow back, MV inlet forward; 3 = PV flow back, MV inlet back" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="hybrid.energy2" valueReference="221" description="active hybrid state of energy, chamber 2: 0 = PV flow forward, sigmaS out; 1 = PV flow forward, sigmaS back; 2 = PV flow back, sigmaS out; 3 = PV flow back, sigmaS back" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="hybrid.energy3" valueReference="222" description="active hybrid state of energy, chamber 3: 0 = MV inlet forward; 1 = MV inlet back" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="hybrid.pvSection" valueReference="223" description="active hybrid state of PV cross-section: 0 = shut; 1 = open" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="hybrid.mvSection" valueReference="224" description="active hybrid state of MV cross-sections: 0 = pulled in (exhaust shut); 1 = exhaust opening; 2 = both ports full; 3 = inlet closing; 4 = released (inlet shut)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="hybrid.pvLimiter" valueReference="225" description="active hybrid state of PV stroke limiter: 0 = seat contact; 1 = free; 2 = upper stop" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="hybrid.mvLimiter" valueReference="226" description="active hybrid state of MV stroke limiter: 0 = lower stop; 1 = free; 2 = upper stop" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="hybrid.pvFlow" valueReference="227" description="active hybrid state of PV flow and speed: 0 = closed; 1 = forward subsonic; 2 = forward choked; 3 = back subsonic; 4 = back choked" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="hybrid.mvInletFlow" valueReference="228" description="active hybrid state of MV inlet flow: 0 = forward subsonic; 1 = forward choked; 2 = back subsonic; 3 = back choked" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="hybrid.mvExhaustFlow" valueReference="229" description="active hybrid state of MV exhaust flow: 0 = subsonic; 1 = choked" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="realTime" valueReference="260" description="bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep takes ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, located events ending a step while at most 3 further step attempts are spent, no look-ahead past the communication point; false = the error-controlled solver at the experiment&apos;s tolerance" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies="13" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="16" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="17" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="9 10" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="11 12" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="13 14" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="9 10 11 12 15" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="9 10 13 14 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="5 6 13 14 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="5 6 11 12" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="9 10 11 12" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="3 4 7 11 12" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="52" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies="53" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="54" dependenciesKind="dependent"/>
      <Unknown index="55" dependencies="55" dependenciesKind="dependent"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="20" dependencies="1 9 10 11 12 13 14 15 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 5 9 10 11 12 13 14 15 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="3 4 5 6 7 9 10 11 12 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="3 4 5 6 7 9 10 11 12 15" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="5 6 9 10 13 14 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="5 6 9 10 13 14 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="27" dependencies="9 10 11 12 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="17 18 19" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="30" dependencies="8 17 18 19" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="3 4 7 11 12" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="5 6 13 14 17" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="5 6 11 12" dependenciesKind="dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="11"/>
      <Unknown index="13"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
