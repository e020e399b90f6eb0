<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CompressorInShell" guid="{04ddd997-fe4c-ee6d-2143-6262eec6fcf7}" description="Hermetic refrigerator compressor on four helical springs in its shell on four rubber grommets to the cabinet: the coupled 12-DoF system, slider-crank and unbalance excitation, exact linear time integration" generationTool="compressor-suspension build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CompressorInShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CompressorInShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
      <DisplayUnit name="kg.cm2" factor="10000"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
      <DisplayUnit name="g.mm" factor="1000000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="Hz/s">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="m2/s3">
      <BaseUnit m="2" s="-3"/>
    </Unit>
    <Unit name="N2.s">
      <BaseUnit kg="2" m="2" s="-3"/>
    </Unit>
    <Unit name="N2.m2.s">
      <BaseUnit kg="2" m="4" s="-3"/>
    </Unit>
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
    </Unit>
    <Unit name="N2">
      <BaseUnit kg="2" m="2" s="-4"/>
    </Unit>
    <Unit name="N2.m2">
      <BaseUnit kg="2" m="4" s="-4"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Arrangement">
      <Enumeration>
        <Item name="explicit" value="0" description="a, b and L as given by mount.a, mount.b, mount.L"/>
        <Item name="narrow" value="1" description="No. 1: a = b = L = 35 mm (assumed)"/>
        <Item name="narrowY" value="2" description="No. 2: a = b = 41.25 mm, L = 30 mm (assumed)"/>
        <Item name="narrowX" value="3" description="No. 3: a = b = 30 mm, L = 41.25 mm (assumed)"/>
        <Item name="initial" value="4" description="No. 4: a = b = L = 41.25 mm (the paper&apos;s Table 3)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Material">
      <Enumeration>
        <Item name="musicWire" value="1" description="music wire, ASTM A228"/>
        <Item name="hardDrawn" value="2" description="hard-drawn wire, ASTM A227 (the paper&apos;s spring steel)"/>
        <Item name="chromeVanadium" value="3" description="chrome-vanadium, ASTM A232"/>
        <Item name="chromeSilicon" value="4" description="chrome-silicon, ASTM A401"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SpringMode">
      <Enumeration>
        <Item name="design" value="1" description="K, k&apos; and h_s from wire diameter, coil diameter, coils, closing index, material"/>
        <Item name="rates" value="2" description="K and k&apos; given directly"/>
        <Item name="ratesFromLength" value="3" description="K given, k&apos; from C1, D and the loaded length h_s (the paper&apos;s Table 3)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DampingModel">
      <Enumeration>
        <Item name="none" value="1" description="no damping"/>
        <Item name="mount" value="2" description="a damper c = beta k in each mount"/>
        <Item name="rayleigh" value="3" description="C = alpha M + beta K_springs"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Excitation">
      <Enumeration>
        <Item name="crank" value="1" description="slider-crank piston force plus rotating unbalance"/>
        <Item name="quadrature" value="2" description="the paper&apos;s verification test: equal forces in X and Y, pi/2 out of phase"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="StartMode">
      <Enumeration>
        <Item name="rest" value="1" description="at rest in static equilibrium"/>
        <Item name="periodic" value="2" description="on the periodic steady state of the start speed: no start-up transient"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, failed steps"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logCalls" description="the name of every FMI call on an instance (debug)"/>
    <Category name="logEvents" description="time events of Model Exchange (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="body.mass" valueReference="1" description="Mass of the suspended compressor body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="5.49"/>
    </ScalarVariable>
    <ScalarVariable name="body.Ixx" valueReference="2" description="Moment of inertia about the X axis through the CG (I_phi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.01266"/>
    </ScalarVariable>
    <ScalarVariable name="body.Iyy" valueReference="3" description="Moment of inertia about the Y axis through the CG (I_theta)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.01165"/>
    </ScalarVariable>
    <ScalarVariable name="body.Izz" valueReference="4" description="Moment of inertia about the Z axis through the CG (I_psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.009669"/>
    </ScalarVariable>
    <ScalarVariable name="body.Ixy" valueReference="5" description="Product of inertia integral of x*y dm (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.Ixz" valueReference="6" description="Product of inertia integral of x*z dm (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.Iyz" valueReference="7" description="Product of inertia integral of y*z dm (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.cgHeight" valueReference="8" description="Height d of the CG above the spring tops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1" start="0.05761"/>
    </ScalarVariable>
    <ScalarVariable name="mount.arrangement" valueReference="9" description="Spring arrangement: 0 explicit (mount.a, mount.b, mount.L), 1-4 the paper&apos;s symmetric layouts" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="Arrangement" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="mount.a" valueReference="10" description="X distance a from the CG to springs 1 and 2 (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.04125"/>
    </ScalarVariable>
    <ScalarVariable name="mount.b" valueReference="11" description="X distance b from the CG to springs 3 and 4 (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.04125"/>
    </ScalarVariable>
    <ScalarVariable name="mount.L" valueReference="12" description="Half distance L between the springs in Y (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.04125"/>
    </ScalarVariable>
    <ScalarVariable name="mount.gravityStiffness" valueReference="13" description="Include the gravity preload geometric stiffness (K_phiphi, K_thetatheta minus m g d)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="spring.mode" valueReference="14" description="How the spring rates are obtained: 1 design, 2 rates, 3 ratesFromLength" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="SpringMode" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="spring.d" valueReference="15" description="Wire diameter d (Table 4: 0.8 to 2 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0008" max="0.002" start="0.0017"/>
    </ScalarVariable>
    <ScalarVariable name="spring.D" valueReference="16" description="Mean coil diameter D (Table 4: 8 to 20 mm)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.008" max="0.02" start="0.0122"/>
    </ScalarVariable>
    <ScalarVariable name="spring.Na" valueReference="17" description="Number of active coils Na (Table 4: 3 to 15)" causality="parameter" variability="tunable" initial="exact">
      <Integer min="3" max="15" start="8"/>
    </ScalarVariable>
    <ScalarVariable name="spring.xi" valueReference="18" description="Closing index: fractional overrun to closure, F_solid = (1 + xi) m g (Table 4: 0.15 to 20)" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.15" max="20" start="1.28"/>
    </ScalarVariable>
    <ScalarVariable name="spring.material" valueReference="19" description="Wire material: 1 music wire, 2 hard-drawn, 3 chrome-vanadium, 4 chrome-silicon" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="Material" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="spring.K" valueReference="20" description="Axial rate K of one spring (used in the rates modes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="10000000" start="4838"/>
    </ScalarVariable>
    <ScalarVariable name="spring.kLateral" valueReference="21" description="Lateral rate k&apos; of one spring (used in spring.mode = rates)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="10000000" start="2202.1"/>
    </ScalarVariable>
    <ScalarVariable name="spring.C1" valueReference="22" description="Chart coefficient C1 of the lateral-rate formula (Harris and Crede; the paper: 1.25)" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.1" max="100" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="spring.loadedLength" valueReference="23" description="Spring length h_s under the static load (used in spring.mode = ratesFromLength)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.033"/>
    </ScalarVariable>
    <ScalarVariable name="damping.model" valueReference="24" description="Damping: 1 none, 2 mount dampers c = beta k, 3 Rayleigh C = alpha M + beta K_springs" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="DampingModel" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="damping.beta" valueReference="25" description="Stiffness-proportional damping coefficient beta" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="damping.alpha" valueReference="26" description="Mass-proportional damping coefficient alpha (Rayleigh only)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.type" valueReference="27" description="Excitation: 1 crank (piston and unbalance), 2 quadrature test force" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Excitation" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.amplitude" valueReference="28" description="Amplitude of each quadrature test force (the paper&apos;s Table 2: 20 N)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="20"/>
    </ScalarVariable>
    <ScalarVariable name="piston.mass" valueReference="29" description="Reciprocating mass m_p (piston and small end of the rod)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" displayUnit="g" min="0" max="100" start="0.02258"/>
    </ScalarVariable>
    <ScalarVariable name="crank.radius" valueReference="30" description="Crank radius r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="crank.rodLength" valueReference="31" description="Connecting-rod length l (must exceed the crank radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="unbalance.me" valueReference="32" description="Rotating unbalance m_u*epsilon, the counterweight at crank angle + pi" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m" min="0" max="100" start="0.000154"/>
    </ScalarVariable>
    <ScalarVariable name="force.height" valueReference="33" description="Height l_z of the force point above the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.051"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.x" valueReference="34" description="Accelerometer position x relative to the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.03236"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.y" valueReference="35" description="Accelerometer position y relative to the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.03236"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.z" valueReference="36" description="Accelerometer position z relative to the CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="crank.speed" valueReference="37" description="Crank speed (rotations per second)" causality="input" variability="continuous">
      <Real unit="Hz" min="0" max="500" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="env.gravity" valueReference="38" description="Gravitational acceleration, for the static spring load m g" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="shell.mass" valueReference="39" description="Mass m_s of the shell body on the grommets (shell, oil, stator parts not on the springs)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="3.2"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgX" valueReference="40" description="Shell CG position x relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgY" valueReference="41" description="Shell CG position y relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgZ" valueReference="42" description="Shell CG position z relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixx" valueReference="43" description="Shell moment of inertia about the X axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Iyy" valueReference="44" description="Shell moment of inertia about the Y axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Izz" valueReference="45" description="Shell moment of inertia about the Z axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.026"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixy" valueReference="46" description="Shell product of inertia integral of x*y dm about its CG (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixz" valueReference="47" description="Shell product of inertia integral of x*z dm about its CG (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Iyz" valueReference="48" description="Shell product of inertia integral of y*z dm about its CG (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.x" valueReference="49" description="X distance of the four grommets from B (grommets at (+-x, +-y, z))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.075"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.y" valueReference="50" description="Y distance of the four grommets from B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.065"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.z" valueReference="51" description="Height z of the grommets relative to B (negative: below the spring tops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.kx" valueReference="52" description="Rate of one grommet along X" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="80000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.ky" valueReference="53" description="Rate of one grommet along Y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="80000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.kz" valueReference="54" description="Rate of one grommet along Z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="150000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.beta" valueReference="55" description="Stiffness-proportional grommet damping c_g = beta_g k_g (loss factor about 2 pi f beta_g)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.x" valueReference="56" description="Shell accelerometer position x relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.y" valueReference="57" description="Shell accelerometer position y relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.z" valueReference="58" description="Shell accelerometer position z relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="start.mode" valueReference="59" description="Start at rest (1) or on the periodic steady state of the start speed (2)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="StartMode" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="rms.startTime" valueReference="60" description="Time from which rms.x, rms.y, rms.z, rms.objective and rms.cabinet.* average their squares" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.K" valueReference="61" description="Axial rate K of one spring" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.kLateral" valueReference="62" description="Lateral rate k&apos; of one spring" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.hs" valueReference="63" description="Spring length under the static load (0 when spring.mode = rates)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.L0" valueReference="64" description="Free length (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.C" valueReference="65" description="Spring index D/d (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.safetyFactor" valueReference="66" description="Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.bucklingMargin" valueReference="67" description="Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="derived.spring.sag" valueReference="68" description="Static sag m g / (4 K)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f1" valueReference="69" description="Lowest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f2" valueReference="70" description="Second natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f3" valueReference="71" description="Third natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f4" valueReference="72" description="Fourth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f5" valueReference="73" description="Fifth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f6" valueReference="74" description="Sixth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f7" valueReference="75" description="Seventh natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f8" valueReference="76" description="Eighth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f9" valueReference="77" description="Ninth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f10" valueReference="78" description="Tenth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f11" valueReference="79" description="Eleventh natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f12" valueReference="80" description="Highest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.ax" valueReference="81" description="Sensor acceleration along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.ay" valueReference="82" description="Sensor acceleration along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.az" valueReference="83" description="Sensor acceleration along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="cg.x" valueReference="90" description="CG displacement along X from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="cg.vx" valueReference="96" description="CG velocity along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="cg.ax" valueReference="84" description="CG acceleration along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="cg.y" valueReference="91" description="CG displacement along Y from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="cg.vy" valueReference="97" description="CG velocity along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="cg.ay" valueReference="85" description="CG acceleration along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="cg.z" valueReference="92" description="CG displacement along Z from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="cg.vz" valueReference="98" description="CG velocity along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="cg.az" valueReference="86" description="CG acceleration along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="cg.phi" valueReference="93" description="Rotation about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="cg.omegaX" valueReference="99" description="Angular velocity about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="cg.alphaX" valueReference="87" description="Angular acceleration about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="cg.theta" valueReference="94" description="Rotation about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="cg.omegaY" valueReference="100" description="Angular velocity about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="cg.alphaY" valueReference="88" description="Angular acceleration about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="98"/>
    </ScalarVariable>
    <ScalarVariable name="cg.psi" valueReference="95" description="Rotation about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="cg.omegaZ" valueReference="101" description="Angular velocity about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="cg.alphaZ" valueReference="89" description="Angular acceleration about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="base.Fx" valueReference="102" description="Force on the shell through the springs along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.Fy" valueReference="103" description="Force on the shell through the springs along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.Fz" valueReference="104" description="Force on the shell through the springs along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base.Mx" valueReference="105" description="Moment on the shell about the base centre, X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.My" valueReference="106" description="Moment on the shell about the base centre, Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="base.Mz" valueReference="107" description="Moment on the shell about the base centre, Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.x" valueReference="108" description="Time-average RMS of sensor.ax since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms.y" valueReference="109" description="Time-average RMS of sensor.ay since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms.z" valueReference="110" description="Time-average RMS of sensor.az since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms.objective" valueReference="111" description="The paper&apos;s Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="crank.angle" valueReference="112" description="Crank angle, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mount.excursion" valueReference="113" description="Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.x" valueReference="114" description="Shell displacement at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.y" valueReference="115" description="Shell displacement at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.z" valueReference="116" description="Shell displacement at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.phi" valueReference="117" description="Shell rotation about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.theta" valueReference="118" description="Shell rotation about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.psi" valueReference="119" description="Shell rotation about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vx" valueReference="120" description="Shell velocity at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vy" valueReference="121" description="Shell velocity at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vz" valueReference="122" description="Shell velocity at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaX" valueReference="123" description="Shell angular velocity about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaY" valueReference="124" description="Shell angular velocity about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaZ" valueReference="125" description="Shell angular velocity about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="120"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.ax" valueReference="126" description="Shell sensor acceleration along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.ay" valueReference="127" description="Shell sensor acceleration along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.az" valueReference="128" description="Shell sensor acceleration along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fx" valueReference="129" description="Force into the cabinet through the grommets along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fy" valueReference="130" description="Force into the cabinet through the grommets along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fz" valueReference="131" description="Force into the cabinet through the grommets along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Mx" valueReference="132" description="Moment into the cabinet about B&apos;s rest position, X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.My" valueReference="133" description="Moment into the cabinet about B&apos;s rest position, Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Mz" valueReference="134" description="Moment into the cabinet about B&apos;s rest position, Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fx" valueReference="135" description="Time-average RMS of cabinet.Fx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fy" valueReference="136" description="Time-average RMS of cabinet.Fy since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fz" valueReference="137" description="Time-average RMS of cabinet.Fz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Mx" valueReference="138" description="Time-average RMS of cabinet.Mx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.My" valueReference="139" description="Time-average RMS of cabinet.My since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Mz" valueReference="140" description="Time-average RMS of cabinet.Mz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.F" valueReference="141" description="sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="crank.speedRate" valueReference="142" description="Rate of crank.speed (connect the drive&apos;s crank.speedRate): the crank&apos;s angular acceleration over 2 pi, which enters the piston and unbalance forces" causality="input" variability="continuous">
      <Real unit="Hz/s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.ax" valueReference="143" description="Shell acceleration at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="shell.ay" valueReference="144" description="Shell acceleration at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="shell.az" valueReference="145" description="Shell acceleration at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaX" valueReference="146" description="Shell angular acceleration about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaY" valueReference="147" description="Shell angular acceleration about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="125"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaZ" valueReference="148" description="Shell angular acceleration about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="126"/>
    </ScalarVariable>
    <ScalarVariable name="crank.rotation" valueReference="149" description="Crank angle turned since the start: the continuous state behind crank.angle (which is it modulo 2 pi)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="der(crank.rotation)" valueReference="150" description="Rate of crank.rotation: 2 pi crank.speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="150"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.x" valueReference="151" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.y" valueReference="152" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.z" valueReference="153" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s3"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fx" valueReference="154" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fy" valueReference="155" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fz" valueReference="156" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Mx" valueReference="157" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.My" valueReference="158" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Mz" valueReference="159" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.x)" valueReference="160" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="152"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.y)" valueReference="161" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="153"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.z)" valueReference="162" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="m2/s4" derivative="154"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fx)" valueReference="163" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="155"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fy)" valueReference="164" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="156"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fz)" valueReference="165" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="157"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Mx)" valueReference="166" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="158"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.My)" valueReference="167" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="159"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Mz)" valueReference="168" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="160"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="82" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="83" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="84" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="103" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="104" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="105" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="106" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="107" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="108" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="109" dependencies="1 152"/>
      <Unknown index="110" dependencies="1 153"/>
      <Unknown index="111" dependencies="1 154"/>
      <Unknown index="112" dependencies="1 152 153 154"/>
      <Unknown index="113" dependencies="150"/>
      <Unknown index="114" dependencies="85 88 91 94 97 100"/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="128" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="129" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="130" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="131" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="132" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="133" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="134" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="135" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="136" dependencies="1 155"/>
      <Unknown index="137" dependencies="1 156"/>
      <Unknown index="138" dependencies="1 157"/>
      <Unknown index="139" dependencies="1 158"/>
      <Unknown index="140" dependencies="1 159"/>
      <Unknown index="141" dependencies="1 160"/>
      <Unknown index="142" dependencies="1 155 156 157"/>
      <Unknown index="144" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="145" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="146" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="147" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="148" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="149" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
    </Outputs>
    <Derivatives>
      <Unknown index="86" dependencies="86"/>
      <Unknown index="89" dependencies="89"/>
      <Unknown index="92" dependencies="92"/>
      <Unknown index="95" dependencies="95"/>
      <Unknown index="98" dependencies="98"/>
      <Unknown index="101" dependencies="101"/>
      <Unknown index="121" dependencies="121"/>
      <Unknown index="122" dependencies="122"/>
      <Unknown index="123" dependencies="123"/>
      <Unknown index="124" dependencies="124"/>
      <Unknown index="125" dependencies="125"/>
      <Unknown index="126" dependencies="126"/>
      <Unknown index="87" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="90" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="93" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="96" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="99" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="102" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="144" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="145" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="146" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="147" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="148" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="149" dependencies="85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="151" dependencies="38"/>
      <Unknown index="161" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="162" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="163" dependencies="38 85 86 88 89 91 92 94 95 97 98 100 101 115 116 117 118 119 120 121 122 123 124 125 126 143 150"/>
      <Unknown index="164" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="165" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="166" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="167" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="168" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
      <Unknown index="169" dependencies="115 116 117 118 119 120 121 122 123 124 125 126"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="62" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="63" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="64" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="65" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="66" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="67" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="69" dependencies="2 3 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 39"/>
      <Unknown index="70" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="71" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="72" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="75" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="76" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="77" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="78" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="79" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="80" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="81" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56"/>
      <Unknown index="82" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="83" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="84" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="85" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="88" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="89" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="90" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="91" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="92" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="93" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="94" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="95" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="96" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="97" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="98" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="99" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="100" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="101" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="102" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 143"/>
      <Unknown index="103" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="104" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="105" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="106" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="107" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="108" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="115" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="116" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="117" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="118" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="119" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="120" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="121" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="122" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="123" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="124" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="125" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="126" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="127" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="128" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="129" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60"/>
      <Unknown index="130" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="131" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="132" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="133" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="134" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="135" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="144" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="145" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="146" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="147" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="148" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="149" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60"/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies="38"/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61 143"/>
      <Unknown index="162" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61 143"/>
      <Unknown index="163" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61 143"/>
      <Unknown index="164" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
      <Unknown index="165" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
      <Unknown index="166" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
      <Unknown index="167" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
      <Unknown index="168" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
      <Unknown index="169" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 60 61"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
