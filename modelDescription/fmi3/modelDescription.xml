<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ProtectionValve" instantiationToken="{c8a14379-844a-f3ad-19b1-340ff889eadb}" description="Electronically actuated single protection valve of a truck air-brake system: lumped hybrid model with its magnet valve (34 hybrid states), integrated by an internal stiff Rosenbrock solver with located events" author="Protection valve FMU developers" version="0.1.0" license="MIT" generationTool="fmi-shell packaging 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ProtectionValve" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="ProtectionValve" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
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
    <Float64 name="time" valueReference="1000000000" description="Simulation time: the FMU&apos;s clock" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="sigmaC" valueReference="20" description="compressor flow into the input chamber (&gt;= 0, assumption A6)" causality="input" variability="continuous" unit="kg/s" min="0.0" nominal="0.01" start="0.01"/>
    <Float64 name="TC" valueReference="21" description="temperature of the compressor flow" causality="input" variability="continuous" unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    <Float64 name="sigmaS" valueReference="22" description="flow out of the output chamber into the brake system (&lt; 0: back-flow)" causality="input" variability="continuous" unit="kg/s" nominal="0.01" start="0.0"/>
    <Float64 name="TS" valueReference="23" description="temperature of back-flow from the brake system" causality="input" variability="continuous" unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    <Float64 name="Tenv" valueReference="24" description="environment temperature" causality="input" variability="continuous" unit="K" min="1.0" max="10000.0" nominal="293.0" start="293.0"/>
    <Float64 name="penv" valueReference="25" description="environment pressure" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    <Float64 name="pCircuit" valueReference="19" description="pressure at the far end of the circuit line (circuitPort = 2: the circuit&apos;s reservoir; the valve integrates the line&apos;s flow itself); unused with circuitPort = 1" causality="input" variability="continuous" unit="Pa" displayUnit="bar" min="1.0" max="10000000.0" nominal="100000.0" start="100000.0"/>
    <Float64 name="U" valueReference="26" description="magnet valve (solenoid) voltage" causality="input" variability="continuous" unit="V" nominal="24.0" start="0.0"/>
    <Float64 name="m1" valueReference="1" description="gas mass in the input chamber; at the start p1*V1/(R*T1_0) (state)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="p1" valueReference="2" description="input chamber pressure (state)" causality="output" variability="continuous" initial="exact" unit="Pa" displayUnit="bar" start="710000.0"/>
    <Float64 name="m2" valueReference="3" description="gas mass in the output chamber; at the start p2*V2/(R*T2_0) (state)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="p2" valueReference="4" description="output chamber pressure (state)" causality="output" variability="continuous" initial="exact" unit="Pa" displayUnit="bar" start="100000.0"/>
    <Float64 name="m3" valueReference="5" description="gas mass in the control chamber; at the start p3*V3/(R*T3_0) (state)" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="p3" valueReference="6" description="control chamber pressure (state)" causality="output" variability="continuous" initial="exact" unit="Pa" displayUnit="bar" start="100000.0"/>
    <Float64 name="xPV" valueReference="7" description="protection valve piston stroke (0 = seated, xPVmax = full opening) (state)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="vPV" valueReference="8" description="protection valve piston speed (state)" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="xMV" valueReference="9" description="magnet valve air gap (0 = pulled in: inlet open, exhaust shut; xMVmax = released) (state)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0007"/>
    <Float64 name="vMV" valueReference="10" description="magnet valve body speed (state)" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="I" valueReference="11" description="solenoid current (state)" causality="output" variability="continuous" initial="exact" unit="A" start="0.0"/>
    <Float64 name="der(m1)" valueReference="27" description="time derivative of m1 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="1"/>
    <Float64 name="der(p1)" valueReference="28" description="time derivative of p1 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="2"/>
    <Float64 name="der(m2)" valueReference="29" description="time derivative of m2 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="3"/>
    <Float64 name="der(p2)" valueReference="30" description="time derivative of p2 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="4"/>
    <Float64 name="der(m3)" valueReference="31" description="time derivative of m3 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="5"/>
    <Float64 name="der(p3)" valueReference="32" description="time derivative of p3 (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="6"/>
    <Float64 name="der(xPV)" valueReference="33" description="time derivative of xPV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="7"/>
    <Float64 name="der(vPV)" valueReference="34" description="time derivative of vPV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="8"/>
    <Float64 name="der(xMV)" valueReference="35" description="time derivative of xMV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="9"/>
    <Float64 name="der(vMV)" valueReference="36" description="time derivative of vMV (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="10"/>
    <Float64 name="der(I)" valueReference="37" description="time derivative of I (the model&apos;s right-hand side at the current point and hybrid mode)" causality="local" variability="continuous" initial="calculated" unit="A/s" derivative="11"/>
    <Float64 name="T1" valueReference="40" description="input chamber temperature" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="T2" valueReference="41" description="output chamber temperature" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="T3" valueReference="42" description="control chamber temperature" causality="output" variability="continuous" initial="calculated" unit="K"/>
    <Float64 name="sigmaPV" valueReference="43" description="protection valve flow, input to output chamber" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="sigmaMVin" valueReference="44" description="magnet valve inlet flow, input to control chamber" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="sigmaMVexh" valueReference="45" description="magnet valve exhaust flow, control chamber to environment" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="sigmaLeak" valueReference="46" description="leak flow, output chamber to environment" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="sPV" valueReference="47" description="gas speed at the protection valve&apos;s vena contracta" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="sigmaCircuit" valueReference="48" description="flow out of the output chamber into the brake circuit: the input sigmaS (circuitPort = 1) or the flow through the circuit line to pCircuit (circuitPort = 2; &lt; 0: back-flow)" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="phi" valueReference="60" description="cone pitch angle of the pressure distribution (22)" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="db" valueReference="61" description="boundary diameter between the p1 and p2 surfaces of the piston" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_PV1" valueReference="62" description="force of the input pressure on the piston&apos;s ring surface (23)" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_PV2" valueReference="63" description="force of the output pressure on the piston&apos;s inner surface (24)" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_PVlim" valueReference="64" description="stroke limiter force on the piston (1)-(3)" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_MVlim" valueReference="65" description="stroke limiter force on the magnet valve body" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="F_mag" valueReference="66" description="magnetic force on the magnet valve body, pulling the air gap shut" causality="local" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="A_PV" valueReference="67" description="streaming cross-section of the protection valve (25)" causality="local" variability="continuous" initial="calculated" unit="m2"/>
    <Float64 name="A_MVin" valueReference="68" description="magnet valve inlet cross-section" causality="local" variability="continuous" initial="calculated" unit="m2"/>
    <Float64 name="A_MVexh" valueReference="69" description="magnet valve exhaust cross-section" causality="local" variability="continuous" initial="calculated" unit="m2"/>
    <Float64 name="R_sum" valueReference="70" description="total magnetic resistance of the solenoid circuit (30)" causality="local" variability="continuous" initial="calculated" unit="A/(V.s)"/>
    <Float64 name="L" valueReference="71" description="solenoid inductance N^2/R_sum (20)" causality="local" variability="continuous" initial="calculated" unit="H"/>
    <Float64 name="mSupply" valueReference="90" description="mass into the input chamber through the supply port (sigmaC) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="mCircuit" valueReference="91" description="mass out of the output chamber into the brake circuit since the start (sigmaS by flow, the line&apos;s flow sigmaCircuit by pressure): the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="mExhaust" valueReference="92" description="mass out of the control chamber through the magnet valve&apos;s exhaust (sigmaMVexh) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="mLeak" valueReference="93" description="mass out of the output chamber through the leak (sigmaLeak) since the start: the chamber masses change by mSupply - mCircuit - mExhaust - mLeak" causality="output" variability="continuous" initial="calculated" unit="kg"/>
    <Float64 name="sigmaCircuitStep" valueReference="97" description="mean flow into the brake circuit over the last communication step (the change of mCircuit over the step, divided by it; 0 before the first step; the current sigmaCircuit in model exchange): hand it to a circuit model by flow, and it receives exactly the air that left the valve, a step late with a Jacobi-type master" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="sigmaCircuitNext" valueReference="98" description="flow to hand the brake circuit for the next communication step, fixed at the end of the last one: the port&apos;s flow then plus the air the circuit has been handed too little so far through this output (mCircuit less the integral of this output over the steps taken, spread over a step as long as the last), so that a circuit fed by it receives exactly the valve&apos;s air, less one step&apos;s forecast error in transit, without lagging a step behind as sigmaCircuitStep does (model exchange: sigmaCircuit)" causality="output" variability="continuous" initial="calculated" unit="kg/s"/>
    <Float64 name="der(mSupply)" valueReference="86" description="time derivative of mSupply: the flow sigmaC" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="90"/>
    <Float64 name="der(mCircuit)" valueReference="87" description="time derivative of mCircuit: the flow sigmaCircuit" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="91"/>
    <Float64 name="der(mExhaust)" valueReference="88" description="time derivative of mExhaust: the flow sigmaMVexh" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="92"/>
    <Float64 name="der(mLeak)" valueReference="89" description="time derivative of mLeak: the flow sigmaLeak" causality="local" variability="continuous" initial="calculated" unit="kg/s" derivative="93"/>
    <Float64 name="p1Start" valueReference="94" description="start value of p1, as a parameter: the same value as p1&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="710000.0"/>
    <Float64 name="p2Start" valueReference="95" description="start value of p2, as a parameter: the same value as p2&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    <Float64 name="p3Start" valueReference="96" description="start value of p3, as a parameter: the same value as p3&apos;s own start (set either); for importers that set start values of parameters and inputs only, such as libcosim from an SSP" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" min="0.0" start="100000.0"/>
    <Float64 name="a1" valueReference="100" description="pressure distribution parameter 1 of the protection valve (cone angle at zero speed)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="a2" valueReference="101" description="pressure distribution parameter 2 of the protection valve (cone angle per gas speed)" causality="parameter" variability="fixed" initial="exact" unit="rad.s/m" start="0.0002"/>
    <Float64 name="A1" valueReference="102" description="heat-transfer surface of the input chamber" causality="parameter" variability="fixed" initial="exact" unit="m2" start="0.1"/>
    <Float64 name="A2" valueReference="103" description="heat-transfer surface of the output chamber" causality="parameter" variability="fixed" initial="exact" unit="m2" start="0.01"/>
    <Float64 name="A3" valueReference="104" description="heat-transfer surface of the control chamber" causality="parameter" variability="fixed" initial="exact" unit="m2" start="0.001"/>
    <Float64 name="alphaMV" valueReference="105" description="contraction coefficient of the magnet valve ports" causality="parameter" variability="fixed" initial="exact" max="1.0" start="0.7"/>
    <Float64 name="alphaPV" valueReference="106" description="contraction coefficient of the protection valve" causality="parameter" variability="fixed" initial="exact" max="1.0" start="0.8"/>
    <Float64 name="cMV" valueReference="107" description="stiffness of the magnet valve spring" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="1100.0"/>
    <Float64 name="cMVlim" valueReference="108" description="stiffness of the magnet valve stroke limiter" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="10000000.0"/>
    <Float64 name="cPV" valueReference="109" description="stiffness of the protection valve spring" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="15000.0"/>
    <Float64 name="cPVlim" valueReference="110" description="stiffness of the protection valve stroke limiter" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="280000000.0"/>
    <Float64 name="d1" valueReference="111" description="diameter of the protection valve piston" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.023"/>
    <Float64 name="d2" valueReference="112" description="valve seat diameter of the protection valve" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.012"/>
    <Float64 name="dMB" valueReference="113" description="magnet valve body diameter" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.008"/>
    <Float64 name="dMVin" valueReference="114" description="magnet valve inlet port diameter" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.001"/>
    <Float64 name="dMVexh" valueReference="115" description="magnet valve exhaust port diameter" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.001"/>
    <Float64 name="k1" valueReference="116" description="heat transfer coefficient of the input chamber" causality="parameter" variability="fixed" initial="exact" unit="W/(m2.K)" min="0.0" start="100.0"/>
    <Float64 name="k2" valueReference="117" description="heat transfer coefficient of the output chamber" causality="parameter" variability="fixed" initial="exact" unit="W/(m2.K)" min="0.0" start="100.0"/>
    <Float64 name="k3" valueReference="118" description="heat transfer coefficient of the control chamber" causality="parameter" variability="fixed" initial="exact" unit="W/(m2.K)" min="0.0" start="100.0"/>
    <Float64 name="kMV" valueReference="119" description="damping coefficient of the magnet valve body" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="10.0"/>
    <Float64 name="kPV" valueReference="120" description="damping coefficient of the protection valve piston" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" start="50.0"/>
    <Float64 name="kappa" valueReference="121" description="adiabatic exponent of air" causality="parameter" variability="fixed" initial="exact" start="1.4"/>
    <Float64 name="mMV" valueReference="122" description="mass of the magnet valve body" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-5" max="10.0" start="0.002"/>
    <Float64 name="mPV" valueReference="123" description="mass of the protection valve piston" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-5" max="10.0" start="0.02"/>
    <Float64 name="N" valueReference="124" description="number of solenoid turns" causality="parameter" variability="fixed" initial="exact" start="2200.0"/>
    <Float64 name="Rel" valueReference="125" description="electric resistance of the solenoid (Table 1&apos;s R)" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="30.0"/>
    <Float64 name="RMB" valueReference="126" description="magnetic resistance of the valve body" causality="parameter" variability="fixed" initial="exact" unit="A/(V.s)" start="10000.0"/>
    <Float64 name="RMC1" valueReference="127" description="magnetic resistance of air clearance 1" causality="parameter" variability="fixed" initial="exact" unit="A/(V.s)" start="19000000.0"/>
    <Float64 name="RMF" valueReference="128" description="magnetic resistance of the magnet valve frame" causality="parameter" variability="fixed" initial="exact" unit="A/(V.s)" start="10000.0"/>
    <Float64 name="RMP" valueReference="129" description="magnetic resistance of the plug part" causality="parameter" variability="fixed" initial="exact" unit="A/(V.s)" start="10000.0"/>
    <Float64 name="R" valueReference="130" description="specific gas constant of air" causality="parameter" variability="fixed" initial="exact" unit="J/(kg.K)" start="287.14"/>
    <Float64 name="V1" valueReference="131" description="input chamber volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-7" max="10.0" start="0.1"/>
    <Float64 name="V2" valueReference="132" description="output chamber volume" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-7" max="10.0" start="0.001"/>
    <Float64 name="V3" valueReference="133" description="control chamber volume (with the magnet valve&apos;s inner volume, A8)" causality="parameter" variability="fixed" initial="exact" unit="m3" min="1e-7" max="10.0" start="5e-6"/>
    <Float64 name="x0MV" valueReference="134" description="spring preset stroke of the magnet valve (Table 1&apos;s x_MV0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0025"/>
    <Float64 name="xMVmax" valueReference="135" description="maximal magnet valve stroke (air gap when released)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0007"/>
    <Float64 name="x0PV" valueReference="136" description="spring preset stroke of the protection valve (Table 1&apos;s x_PV0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0125"/>
    <Float64 name="xPVmax" valueReference="137" description="maximal piston stroke" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0025"/>
    <Float64 name="alphaS" valueReference="138" description="contraction coefficient of the leak orifice (circuit defect, 4.1.2)" causality="parameter" variability="fixed" initial="exact" max="1.0" start="0.8"/>
    <Float64 name="dS" valueReference="139" description="diameter of the leak orifice from the output chamber to the environment (0 = no leak)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.0"/>
    <Float64 name="dpLam" valueReference="140" description="pressure difference below which orifice flows are blended to a finite slope" causality="parameter" variability="fixed" initial="exact" unit="Pa" displayUnit="bar" start="100.0"/>
    <Float64 name="T1_0" valueReference="141" description="input chamber temperature at the start" causality="parameter" variability="fixed" initial="exact" unit="K" start="293.0"/>
    <Float64 name="T2_0" valueReference="142" description="output chamber temperature at the start" causality="parameter" variability="fixed" initial="exact" unit="K" start="293.0"/>
    <Float64 name="T3_0" valueReference="143" description="control chamber temperature at the start" causality="parameter" variability="fixed" initial="exact" unit="K" start="293.0"/>
    <Int32 name="circuitPort" valueReference="144" description="how the circuit port is connected (structural): 1 = by flow, the input sigmaS as in the paper; 2 = by pressure, the valve integrates the flow through the circuit line (dLine, alphaLine) from the output chamber to the input pCircuit itself (docs/model.md: beyond the paper)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="dLine" valueReference="145" description="inner diameter of the circuit line&apos;s narrowest section (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.008"/>
    <Float64 name="alphaLine" valueReference="146" description="contraction coefficient of the circuit line (circuitPort = 2)" causality="parameter" variability="fixed" initial="exact" max="1.0" start="0.8"/>
    <Float64 name="zetaPVlim" valueReference="147" description="damping ratio of the protection valve piston&apos;s contact with its stroke limiters (seat and upper stop; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaPVlim*sqrt(cPVlim*mPV)*vPV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0"/>
    <Float64 name="zetaMVlim" valueReference="148" description="damping ratio of the magnet valve body&apos;s contact with its stroke limiters (pulled in and released; docs/model.md: beyond the paper): in contact the limiter adds the damping force -2*zetaMVlim*sqrt(cMVlim*mMV)*vMV and never pulls; 0 = the paper&apos;s undamped limiter spring" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0"/>
    <Int32 name="solverSteps" valueReference="200" description="accepted steps of the internal solver so far (all work, including steps past a communication point that a later input change discarded)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="solverRejected" valueReference="201" description="rejected step attempts of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="solverEvents" valueReference="202" description="located hybrid events (switching-surface crossings) so far that stand: an event past a communication point that an input change there undid is not counted" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="solverRhs" valueReference="203" description="right-hand side evaluations of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="solverJacobians" valueReference="204" description="Jacobian evaluations of the internal solver so far (all work)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.energy1" valueReference="220" description="active hybrid state of energy, chamber 1: 0 = PV flow forward, MV inlet forward; 1 = PV flow forward, MV inlet back; 2 = PV flow back, MV inlet forward; 3 = PV flow back, MV inlet back" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.energy2" valueReference="221" description="active hybrid state of energy, chamber 2: 0 = PV flow forward, sigmaS out; 1 = PV flow forward, sigmaS back; 2 = PV flow back, sigmaS out; 3 = PV flow back, sigmaS back" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.energy3" valueReference="222" description="active hybrid state of energy, chamber 3: 0 = MV inlet forward; 1 = MV inlet back" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.pvSection" valueReference="223" description="active hybrid state of PV cross-section: 0 = shut; 1 = open" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.mvSection" valueReference="224" description="active hybrid state of MV cross-sections: 0 = pulled in (exhaust shut); 1 = exhaust opening; 2 = both ports full; 3 = inlet closing; 4 = released (inlet shut)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.pvLimiter" valueReference="225" description="active hybrid state of PV stroke limiter: 0 = seat contact; 1 = free; 2 = upper stop" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.mvLimiter" valueReference="226" description="active hybrid state of MV stroke limiter: 0 = lower stop; 1 = free; 2 = upper stop" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.pvFlow" valueReference="227" description="active hybrid state of PV flow and speed: 0 = closed; 1 = forward subsonic; 2 = forward choked; 3 = back subsonic; 4 = back choked" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.mvInletFlow" valueReference="228" description="active hybrid state of MV inlet flow: 0 = forward subsonic; 1 = forward choked; 2 = back subsonic; 3 = back choked" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="hybrid.mvExhaustFlow" valueReference="229" description="active hybrid state of MV exhaust flow: 0 = subsonic; 1 = choked" causality="local" variability="discrete" initial="calculated"/>
    <Boolean name="realTime" valueReference="260" description="bounded work per communication step, for hardware-in-the-loop rigs (docs/real-time.md): each doStep takes ceil(step/1 ms) fixed steps of the Rosenbrock method (Rodas5P, L-stable) with no error test, located events ending a step while at most 3 further step attempts are spent, no look-ahead past the communication point; false = the error-controlled solver at the experiment&apos;s tolerance" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="eventIndicator1" valueReference="1000000001" description="model exchange&apos;s event indicator 1 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator2" valueReference="1000000002" description="model exchange&apos;s event indicator 2 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator3" valueReference="1000000003" description="model exchange&apos;s event indicator 3 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator4" valueReference="1000000004" description="model exchange&apos;s event indicator 4 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator5" valueReference="1000000005" description="model exchange&apos;s event indicator 5 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
    <Float64 name="eventIndicator6" valueReference="1000000006" description="model exchange&apos;s event indicator 6 of 6: its sign changes where the hybrid mode changes" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1" dependenciesKind="dependent"/>
    <Output valueReference="2" dependencies="2" dependenciesKind="dependent"/>
    <Output valueReference="3" dependencies="3" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies="4" dependenciesKind="dependent"/>
    <Output valueReference="5" dependencies="5" dependenciesKind="dependent"/>
    <Output valueReference="6" dependencies="6" dependenciesKind="dependent"/>
    <Output valueReference="7" dependencies="7" dependenciesKind="dependent"/>
    <Output valueReference="8" dependencies="8" dependenciesKind="dependent"/>
    <Output valueReference="9" dependencies="9" dependenciesKind="dependent"/>
    <Output valueReference="10" dependencies="10" dependenciesKind="dependent"/>
    <Output valueReference="11" dependencies="11" dependenciesKind="dependent"/>
    <Output valueReference="40" dependencies="1 2" dependenciesKind="dependent dependent"/>
    <Output valueReference="41" dependencies="3 4" dependenciesKind="dependent dependent"/>
    <Output valueReference="42" dependencies="5 6" dependenciesKind="dependent dependent"/>
    <Output valueReference="43" dependencies="1 2 3 4 7" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies="1 2 5 6 9" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies="24 25 5 6 9" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="24 25 3 4" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="22 23 19 3 4" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="90" dependencies="90" dependenciesKind="dependent"/>
    <Output valueReference="91" dependencies="91" dependenciesKind="dependent"/>
    <Output valueReference="92" dependencies="92" dependenciesKind="dependent"/>
    <Output valueReference="93" dependencies="93" dependenciesKind="dependent"/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <ContinuousStateDerivative valueReference="27" dependencies="20 1 2 3 4 5 6 7 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="28" dependencies="20 21 24 1 2 3 4 5 6 7 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="29" dependencies="22 23 24 25 19 1 2 3 4 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="30" dependencies="22 23 24 25 19 1 2 3 4 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="31" dependencies="24 25 1 2 5 6 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="32" dependencies="24 25 1 2 5 6 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="33" dependencies="8" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="34" dependencies="1 2 3 4 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="35" dependencies="10" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="36" dependencies="9 10 11" dependenciesKind="dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="37" dependencies="26 9 10 11" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="86" dependencies="20" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="87" dependencies="22 23 19 3 4" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="88" dependencies="24 25 5 6 9" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="89" dependencies="24 25 3 4" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <EventIndicator valueReference="1000000001"/>
    <EventIndicator valueReference="1000000002"/>
    <EventIndicator valueReference="1000000003"/>
    <EventIndicator valueReference="1000000004"/>
    <EventIndicator valueReference="1000000005"/>
    <EventIndicator valueReference="1000000006"/>
  </ModelStructure>
</fmiModelDescription>
