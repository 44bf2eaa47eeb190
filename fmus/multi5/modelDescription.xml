<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MultiCircuitValve5" guid="{9b83c24e-0ea5-8847-af95-e47450a7c537}" description="Multi-circuit protection valve of a truck air-brake system: five elements of the electronically actuated protection valve&apos;s lumped hybrid model on one inlet gallery, integrated together by an internal stiff Rosenbrock solver with located events" author="FMI shell developers of the protection valve project" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MultiCircuitValve5" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="A/(V.s)">
      <BaseUnit kg="-1" m="-2" s="2" A="2"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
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
    <ScalarVariable name="sigmaC" valueReference="0" description="compressor flow into the input chamber (&gt;= 0, assumption A6)" causality="input" variability="continuous">
      <Real unit="kg/s" min="0.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="TC" valueReference="1" description="temperature of the compressor flow" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="Tenv" valueReference="4" description="environment temperature" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="penv" valueReference="5" description="environment pressure" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gallery.m1" valueReference="10" description="gallery gas mass in the input chamber; at the start p1*V1/(R*T1_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gallery.p1" valueReference="11" description="gallery input chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="710000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gallery.p1Start" valueReference="30" description="start value of gallery.p1, as a parameter: the same value as gallery.p1&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="710000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="gallery.T1" valueReference="40" description="gallery temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="mSupply" valueReference="90" description="mass into the gallery through the supply (sigmaC) since the start: the part&apos;s air changes by mSupply less every element&apos;s mCircuit, mExhaust and mLeak" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="gallery.V1" valueReference="100" description="gallery volume: the supply&apos;s piping and the input chambers of every element, one volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="gallery.A1" valueReference="101" description="heat-transfer surface of the gallery" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="gallery.k1" valueReference="102" description="heat-transfer coefficient of the gallery" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="gallery.T1_0" valueReference="103" description="gallery temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="solverSteps" valueReference="200" description="accepted steps of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="solverRejected" valueReference="201" description="rejected step attempts of the internal solver so far" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="solverEvents" valueReference="202" description="located hybrid events (switching-surface crossings) so far that stand" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="solverRhs" valueReference="203" description="right-hand side evaluations of the internal solver so far" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="solverJacobians" valueReference="204" description="Jacobian evaluations of the internal solver so far" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="element[1].sigmaS" valueReference="1000" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="element[1].TS" valueReference="1001" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="element[1].pCircuit" valueReference="1002" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="element[1].U" valueReference="1003" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="element[1].m2" valueReference="1010" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="element[1].p2" valueReference="1011" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="element[1].m3" valueReference="1012" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="element[1].p3" valueReference="1013" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="element[1].xPV" valueReference="1014" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="element[1].vPV" valueReference="1015" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="element[1].xMV" valueReference="1016" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="element[1].vMV" valueReference="1017" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="element[1].I" valueReference="1018" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="element[1].p2Start" valueReference="1030" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="element[1].p3Start" valueReference="1031" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="element[1].T2" valueReference="1040" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="element[1].T3" valueReference="1041" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="element[1].sigmaPV" valueReference="1042" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="element[1].sigmaMVin" valueReference="1043" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="element[1].sigmaMVexh" valueReference="1044" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="element[1].sigmaLeak" valueReference="1045" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="element[1].sPV" valueReference="1046" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="element[1].sigmaCircuit" valueReference="1047" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="element[1].mCircuit" valueReference="1090" description="mass out of the output chamber into the element&apos;s circuit since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="element[1].mExhaust" valueReference="1091" description="mass out of the control chamber through the magnet valve&apos;s exhaust since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="element[1].mLeak" valueReference="1092" description="mass out of the output chamber through the leak (dS) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="element[1].sigmaCircuitStep" valueReference="1097" description="mean flow into the element&apos;s circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element&apos;s air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="element[1].sigmaCircuitNext" valueReference="1098" description="flow to hand the element&apos;s circuit for the next communication step: the port&apos;s flow at the end of the last one plus the air the circuit has been handed too little so far through this output" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="element[1].a1" valueReference="1100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="element[1].a2" valueReference="1101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="element[1].A2" valueReference="1103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="element[1].A3" valueReference="1104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="element[1].alphaMV" valueReference="1105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="element[1].alphaPV" valueReference="1106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="element[1].cMV" valueReference="1107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="element[1].cMVlim" valueReference="1108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="element[1].cPV" valueReference="1109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="element[1].cPVlim" valueReference="1110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="element[1].d1" valueReference="1111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="element[1].d2" valueReference="1112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="element[1].dMB" valueReference="1113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="element[1].dMVin" valueReference="1114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="element[1].dMVexh" valueReference="1115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="element[1].k2" valueReference="1117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="element[1].k3" valueReference="1118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="element[1].kMV" valueReference="1119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="element[1].kPV" valueReference="1120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="element[1].kappa" valueReference="1121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="element[1].mMV" valueReference="1122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="element[1].mPV" valueReference="1123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="element[1].N" valueReference="1124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="element[1].Rel" valueReference="1125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="element[1].RMB" valueReference="1126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="element[1].RMC1" valueReference="1127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="element[1].RMF" valueReference="1128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="element[1].RMP" valueReference="1129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="element[1].R" valueReference="1130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="element[1].V2" valueReference="1132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="element[1].V3" valueReference="1133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="element[1].x0MV" valueReference="1134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="element[1].xMVmax" valueReference="1135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="element[1].x0PV" valueReference="1136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="element[1].xPVmax" valueReference="1137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="element[1].alphaS" valueReference="1138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="element[1].dS" valueReference="1139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="element[1].dpLam" valueReference="1140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="element[1].T2_0" valueReference="1142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="element[1].T3_0" valueReference="1143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="element[1].circuitPort" valueReference="1144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="element[1].dLine" valueReference="1145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="element[1].alphaLine" valueReference="1146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="element[1].zetaPVlim" valueReference="1147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="element[1].zetaMVlim" valueReference="1148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="element[2].sigmaS" valueReference="2000" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="element[2].TS" valueReference="2001" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="element[2].pCircuit" valueReference="2002" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="element[2].U" valueReference="2003" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="element[2].m2" valueReference="2010" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="element[2].p2" valueReference="2011" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="element[2].m3" valueReference="2012" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="element[2].p3" valueReference="2013" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="element[2].xPV" valueReference="2014" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="element[2].vPV" valueReference="2015" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="element[2].xMV" valueReference="2016" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="element[2].vMV" valueReference="2017" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="element[2].I" valueReference="2018" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="element[2].p2Start" valueReference="2030" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="element[2].p3Start" valueReference="2031" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="element[2].T2" valueReference="2040" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="element[2].T3" valueReference="2041" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="element[2].sigmaPV" valueReference="2042" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="element[2].sigmaMVin" valueReference="2043" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="element[2].sigmaMVexh" valueReference="2044" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="element[2].sigmaLeak" valueReference="2045" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="element[2].sPV" valueReference="2046" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="element[2].sigmaCircuit" valueReference="2047" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="element[2].mCircuit" valueReference="2090" description="mass out of the output chamber into the element&apos;s circuit since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="element[2].mExhaust" valueReference="2091" description="mass out of the control chamber through the magnet valve&apos;s exhaust since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="element[2].mLeak" valueReference="2092" description="mass out of the output chamber through the leak (dS) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="element[2].sigmaCircuitStep" valueReference="2097" description="mean flow into the element&apos;s circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element&apos;s air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="element[2].sigmaCircuitNext" valueReference="2098" description="flow to hand the element&apos;s circuit for the next communication step: the port&apos;s flow at the end of the last one plus the air the circuit has been handed too little so far through this output" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="element[2].a1" valueReference="2100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="element[2].a2" valueReference="2101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="element[2].A2" valueReference="2103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="element[2].A3" valueReference="2104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="element[2].alphaMV" valueReference="2105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="element[2].alphaPV" valueReference="2106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="element[2].cMV" valueReference="2107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="element[2].cMVlim" valueReference="2108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="element[2].cPV" valueReference="2109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="element[2].cPVlim" valueReference="2110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="element[2].d1" valueReference="2111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="element[2].d2" valueReference="2112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="element[2].dMB" valueReference="2113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="element[2].dMVin" valueReference="2114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="element[2].dMVexh" valueReference="2115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="element[2].k2" valueReference="2117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="element[2].k3" valueReference="2118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="element[2].kMV" valueReference="2119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="element[2].kPV" valueReference="2120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="element[2].kappa" valueReference="2121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="element[2].mMV" valueReference="2122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="element[2].mPV" valueReference="2123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="element[2].N" valueReference="2124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="element[2].Rel" valueReference="2125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="element[2].RMB" valueReference="2126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="element[2].RMC1" valueReference="2127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="element[2].RMF" valueReference="2128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="element[2].RMP" valueReference="2129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="element[2].R" valueReference="2130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="element[2].V2" valueReference="2132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="element[2].V3" valueReference="2133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="element[2].x0MV" valueReference="2134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="element[2].xMVmax" valueReference="2135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="element[2].x0PV" valueReference="2136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="element[2].xPVmax" valueReference="2137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="element[2].alphaS" valueReference="2138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="element[2].dS" valueReference="2139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="element[2].dpLam" valueReference="2140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="element[2].T2_0" valueReference="2142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="element[2].T3_0" valueReference="2143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="element[2].circuitPort" valueReference="2144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="element[2].dLine" valueReference="2145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="element[2].alphaLine" valueReference="2146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="element[2].zetaPVlim" valueReference="2147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="element[2].zetaMVlim" valueReference="2148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="element[3].sigmaS" valueReference="3000" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="element[3].TS" valueReference="3001" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="element[3].pCircuit" valueReference="3002" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="element[3].U" valueReference="3003" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="element[3].m2" valueReference="3010" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="element[3].p2" valueReference="3011" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="element[3].m3" valueReference="3012" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="element[3].p3" valueReference="3013" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="element[3].xPV" valueReference="3014" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="element[3].vPV" valueReference="3015" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="element[3].xMV" valueReference="3016" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="element[3].vMV" valueReference="3017" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="element[3].I" valueReference="3018" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="element[3].p2Start" valueReference="3030" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="element[3].p3Start" valueReference="3031" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="element[3].T2" valueReference="3040" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="element[3].T3" valueReference="3041" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="element[3].sigmaPV" valueReference="3042" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="element[3].sigmaMVin" valueReference="3043" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="element[3].sigmaMVexh" valueReference="3044" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="element[3].sigmaLeak" valueReference="3045" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="element[3].sPV" valueReference="3046" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="element[3].sigmaCircuit" valueReference="3047" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="element[3].mCircuit" valueReference="3090" description="mass out of the output chamber into the element&apos;s circuit since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="element[3].mExhaust" valueReference="3091" description="mass out of the control chamber through the magnet valve&apos;s exhaust since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="element[3].mLeak" valueReference="3092" description="mass out of the output chamber through the leak (dS) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="element[3].sigmaCircuitStep" valueReference="3097" description="mean flow into the element&apos;s circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element&apos;s air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="element[3].sigmaCircuitNext" valueReference="3098" description="flow to hand the element&apos;s circuit for the next communication step: the port&apos;s flow at the end of the last one plus the air the circuit has been handed too little so far through this output" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="element[3].a1" valueReference="3100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="element[3].a2" valueReference="3101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="element[3].A2" valueReference="3103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="element[3].A3" valueReference="3104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="element[3].alphaMV" valueReference="3105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="element[3].alphaPV" valueReference="3106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="element[3].cMV" valueReference="3107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="element[3].cMVlim" valueReference="3108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="element[3].cPV" valueReference="3109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="element[3].cPVlim" valueReference="3110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="element[3].d1" valueReference="3111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="element[3].d2" valueReference="3112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="element[3].dMB" valueReference="3113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="element[3].dMVin" valueReference="3114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="element[3].dMVexh" valueReference="3115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="element[3].k2" valueReference="3117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="element[3].k3" valueReference="3118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="element[3].kMV" valueReference="3119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="element[3].kPV" valueReference="3120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="element[3].kappa" valueReference="3121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="element[3].mMV" valueReference="3122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="element[3].mPV" valueReference="3123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="element[3].N" valueReference="3124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="element[3].Rel" valueReference="3125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="element[3].RMB" valueReference="3126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="element[3].RMC1" valueReference="3127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="element[3].RMF" valueReference="3128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="element[3].RMP" valueReference="3129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="element[3].R" valueReference="3130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="element[3].V2" valueReference="3132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="element[3].V3" valueReference="3133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="element[3].x0MV" valueReference="3134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="element[3].xMVmax" valueReference="3135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="element[3].x0PV" valueReference="3136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="element[3].xPVmax" valueReference="3137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="element[3].alphaS" valueReference="3138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="element[3].dS" valueReference="3139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="element[3].dpLam" valueReference="3140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="element[3].T2_0" valueReference="3142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="element[3].T3_0" valueReference="3143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="element[3].circuitPort" valueReference="3144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="element[3].dLine" valueReference="3145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="element[3].alphaLine" valueReference="3146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="element[3].zetaPVlim" valueReference="3147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="element[3].zetaMVlim" valueReference="3148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="element[4].sigmaS" valueReference="4000" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="element[4].TS" valueReference="4001" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="element[4].pCircuit" valueReference="4002" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="element[4].U" valueReference="4003" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="element[4].m2" valueReference="4010" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="element[4].p2" valueReference="4011" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="element[4].m3" valueReference="4012" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="element[4].p3" valueReference="4013" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="element[4].xPV" valueReference="4014" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="element[4].vPV" valueReference="4015" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="element[4].xMV" valueReference="4016" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="element[4].vMV" valueReference="4017" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="element[4].I" valueReference="4018" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="element[4].p2Start" valueReference="4030" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="element[4].p3Start" valueReference="4031" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="element[4].T2" valueReference="4040" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="element[4].T3" valueReference="4041" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="element[4].sigmaPV" valueReference="4042" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="element[4].sigmaMVin" valueReference="4043" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="element[4].sigmaMVexh" valueReference="4044" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="element[4].sigmaLeak" valueReference="4045" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="element[4].sPV" valueReference="4046" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="element[4].sigmaCircuit" valueReference="4047" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="element[4].mCircuit" valueReference="4090" description="mass out of the output chamber into the element&apos;s circuit since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="element[4].mExhaust" valueReference="4091" description="mass out of the control chamber through the magnet valve&apos;s exhaust since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="element[4].mLeak" valueReference="4092" description="mass out of the output chamber through the leak (dS) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="element[4].sigmaCircuitStep" valueReference="4097" description="mean flow into the element&apos;s circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element&apos;s air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="element[4].sigmaCircuitNext" valueReference="4098" description="flow to hand the element&apos;s circuit for the next communication step: the port&apos;s flow at the end of the last one plus the air the circuit has been handed too little so far through this output" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="element[4].a1" valueReference="4100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="element[4].a2" valueReference="4101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="element[4].A2" valueReference="4103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="element[4].A3" valueReference="4104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="element[4].alphaMV" valueReference="4105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="element[4].alphaPV" valueReference="4106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="element[4].cMV" valueReference="4107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="element[4].cMVlim" valueReference="4108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="element[4].cPV" valueReference="4109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="element[4].cPVlim" valueReference="4110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="element[4].d1" valueReference="4111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="element[4].d2" valueReference="4112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="element[4].dMB" valueReference="4113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="element[4].dMVin" valueReference="4114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="element[4].dMVexh" valueReference="4115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="element[4].k2" valueReference="4117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="element[4].k3" valueReference="4118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="element[4].kMV" valueReference="4119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="element[4].kPV" valueReference="4120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="element[4].kappa" valueReference="4121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="element[4].mMV" valueReference="4122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="element[4].mPV" valueReference="4123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="element[4].N" valueReference="4124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="element[4].Rel" valueReference="4125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="element[4].RMB" valueReference="4126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="element[4].RMC1" valueReference="4127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="element[4].RMF" valueReference="4128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="element[4].RMP" valueReference="4129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="element[4].R" valueReference="4130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="element[4].V2" valueReference="4132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="element[4].V3" valueReference="4133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="element[4].x0MV" valueReference="4134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="element[4].xMVmax" valueReference="4135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="element[4].x0PV" valueReference="4136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="element[4].xPVmax" valueReference="4137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="element[4].alphaS" valueReference="4138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="element[4].dS" valueReference="4139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="element[4].dpLam" valueReference="4140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="element[4].T2_0" valueReference="4142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="element[4].T3_0" valueReference="4143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="element[4].circuitPort" valueReference="4144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="element[4].dLine" valueReference="4145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="element[4].alphaLine" valueReference="4146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="element[4].zetaPVlim" valueReference="4147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="element[4].zetaMVlim" valueReference="4148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="element[5].sigmaS" valueReference="5000" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous">
      <Real unit="kg/s" nominal="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="element[5].TS" valueReference="5001" description="temperature of back-flow from the brake system" causality="input" variability="continuous">
      <Real unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="element[5].pCircuit" valueReference="5002" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="element[5].U" valueReference="5003" description="magnet valve (solenoid) voltage" causality="input" variability="continuous">
      <Real unit="V" nominal="24.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="element[5].m2" valueReference="5010" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="element[5].p2" valueReference="5011" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="element[5].m3" valueReference="5012" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="element[5].p3" valueReference="5013" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="element[5].xPV" valueReference="5014" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="element[5].vPV" valueReference="5015" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="element[5].xMV" valueReference="5016" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="element[5].vMV" valueReference="5017" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="element[5].I" valueReference="5018" description="solenoid current (state)" causality="output" variability="continuous" initial="exact">
      <Real unit="A" start="0.0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="element[5].p2Start" valueReference="5030" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="element[5].p3Start" valueReference="5031" description="start value of the chamber pressure, as a parameter: the same value as the state&apos;s own start (set either), for importers that set start values of parameters and inputs only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="element[5].T2" valueReference="5040" description="output chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="element[5].T3" valueReference="5041" description="control chamber temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="element[5].sigmaPV" valueReference="5042" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="element[5].sigmaMVin" valueReference="5043" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="element[5].sigmaMVexh" valueReference="5044" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="element[5].sigmaLeak" valueReference="5045" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="element[5].sPV" valueReference="5046" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="element[5].sigmaCircuit" valueReference="5047" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="element[5].mCircuit" valueReference="5090" description="mass out of the output chamber into the element&apos;s circuit since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="element[5].mExhaust" valueReference="5091" description="mass out of the control chamber through the magnet valve&apos;s exhaust since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="element[5].mLeak" valueReference="5092" description="mass out of the output chamber through the leak (dS) since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="element[5].sigmaCircuitStep" valueReference="5097" description="mean flow into the element&apos;s circuit over the last communication step (the change of mCircuit over it, divided by it; 0 before the first step): hand it to a circuit connected by pressure, and it receives exactly the element&apos;s air" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="element[5].sigmaCircuitNext" valueReference="5098" description="flow to hand the element&apos;s circuit for the next communication step: the port&apos;s flow at the end of the last one plus the air the circuit has been handed too little so far through this output" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="element[5].a1" valueReference="5100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="element[5].a2" valueReference="5101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" start="0.0002"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="element[5].A2" valueReference="5103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="element[5].A3" valueReference="5104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="element[5].alphaMV" valueReference="5105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="element[5].alphaPV" valueReference="5106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="element[5].cMV" valueReference="5107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="1100.0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="element[5].cMVlim" valueReference="5108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="10000000.0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="element[5].cPV" valueReference="5109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="15000.0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="element[5].cPVlim" valueReference="5110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="280000000.0"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="element[5].d1" valueReference="5111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.023"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="element[5].d2" valueReference="5112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.012"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="element[5].dMB" valueReference="5113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="element[5].dMVin" valueReference="5114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="element[5].dMVexh" valueReference="5115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.001"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="element[5].k2" valueReference="5117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="element[5].k3" valueReference="5118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="element[5].kMV" valueReference="5119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="element[5].kPV" valueReference="5120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="element[5].kappa" valueReference="5121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.4"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="element[5].mMV" valueReference="5122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="element[5].mPV" valueReference="5123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-5" max="10.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="element[5].N" valueReference="5124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact">
      <Real start="2200.0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="element[5].Rel" valueReference="5125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="30.0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="element[5].RMB" valueReference="5126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="element[5].RMC1" valueReference="5127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="19000000.0"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="element[5].RMF" valueReference="5128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="element[5].RMP" valueReference="5129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="A/(V.s)" start="10000.0"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="element[5].R" valueReference="5130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" start="287.14"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="element[5].V2" valueReference="5132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="element[5].V3" valueReference="5133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="element[5].x0MV" valueReference="5134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="element[5].xMVmax" valueReference="5135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0007"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="element[5].x0PV" valueReference="5136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="element[5].xPVmax" valueReference="5137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="element[5].alphaS" valueReference="5138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="element[5].dS" valueReference="5139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="element[5].dpLam" valueReference="5140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100.0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="element[5].T2_0" valueReference="5142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="element[5].T3_0" valueReference="5143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="293.0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="element[5].circuitPort" valueReference="5144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="element[5].dLine" valueReference="5145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="element[5].alphaLine" valueReference="5146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real max="1.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="element[5].zetaPVlim" valueReference="5147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="element[5].zetaMVlim" valueReference="5148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="39" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies="19 20 21" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="112" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies="92 93 94" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="185" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies="165 166 167" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="258" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies="238 239 240" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="331" dependencies="3 4" dependenciesKind="dependent dependent"/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies="311 312 313" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="23"/>
      <Unknown index="25"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="96"/>
      <Unknown index="98"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="169"/>
      <Unknown index="171"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="242"/>
      <Unknown index="244"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="315"/>
      <Unknown index="317"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
