<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CompressorInShell" instantiationToken="{2991a275-8a4f-39bb-084f-62148b734bf1}" description="Hermetic refrigerator compressor on four helical springs in its shell on four rubber grommets to the cabinet: the coupled 12-DoF system, slider-crank and unbalance excitation, exact linear time integration" generationTool="compressor-suspension build.rs" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CompressorInShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CompressorInShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64Type name="s" unit="s"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m (mm)" unit="m" displayUnit="mm"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="s (ms)" unit="s" displayUnit="ms"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="kg (g)" unit="kg" displayUnit="g"/>
    <Float64Type name="kg.m" unit="kg.m"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="m/s (mm/s)" unit="m/s" displayUnit="mm/s"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="Hz/s" unit="Hz/s"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="m2/s3" unit="m2/s3"/>
    <Float64Type name="N2.s" unit="N2.s"/>
    <Float64Type name="N2.m2.s" unit="N2.m2.s"/>
    <Float64Type name="m2/s4" unit="m2/s4"/>
    <Float64Type name="N2" unit="N2"/>
    <Float64Type name="N2.m2" unit="N2.m2"/>
    <EnumerationType name="Arrangement">
      <Item name="explicit" value="0" description="a, b and L as given by mount.a, mount.b, mount.L"/>
      <Item name="narrow" value="1" description="No. 1: a = b = L = 35 mm (assumed)"/>
      <Item name="narrowY" value="2" description="No. 2: a = b = 41.25 mm, L = 30 mm (assumed)"/>
      <Item name="narrowX" value="3" description="No. 3: a = b = 30 mm, L = 41.25 mm (assumed)"/>
      <Item name="initial" value="4" description="No. 4: a = b = L = 41.25 mm (the paper&apos;s Table 3)"/>
    </EnumerationType>
    <EnumerationType name="Material">
      <Item name="musicWire" value="1" description="music wire, ASTM A228"/>
      <Item name="hardDrawn" value="2" description="hard-drawn wire, ASTM A227 (the paper&apos;s spring steel)"/>
      <Item name="chromeVanadium" value="3" description="chrome-vanadium, ASTM A232"/>
      <Item name="chromeSilicon" value="4" description="chrome-silicon, ASTM A401"/>
    </EnumerationType>
    <EnumerationType name="SpringMode">
      <Item name="design" value="1" description="K, k&apos; and h_s from wire diameter, coil diameter, coils, closing index, material"/>
      <Item name="rates" value="2" description="K and k&apos; given directly"/>
      <Item name="ratesFromLength" value="3" description="K given, k&apos; from C1, D and the loaded length h_s (the paper&apos;s Table 3)"/>
    </EnumerationType>
    <EnumerationType name="DampingModel">
      <Item name="none" value="1" description="no damping"/>
      <Item name="mount" value="2" description="a damper c = beta k in each mount"/>
      <Item name="rayleigh" value="3" description="C = alpha M + beta K_springs"/>
    </EnumerationType>
    <EnumerationType name="Excitation">
      <Item name="crank" value="1" description="slider-crank piston force plus rotating unbalance"/>
      <Item name="quadrature" value="2" description="the paper&apos;s verification test: equal forces in X and Y, pi/2 out of phase"/>
    </EnumerationType>
    <EnumerationType name="StartMode">
      <Item name="rest" value="1" description="at rest in static equilibrium"/>
      <Item name="periodic" value="2" description="on the periodic steady state of the start speed: no start-up transient"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, failed steps"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logCalls" description="the name of every FMI call on an instance (debug)"/>
    <Category name="logEvents" description="time events of Model Exchange (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="body.mass" valueReference="1" description="Mass of the suspended compressor body" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="1000" start="5.49"/>
    <Float64 name="body.Ixx" valueReference="2" description="Moment of inertia about the X axis through the CG (I_phi)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.01266"/>
    <Float64 name="body.Iyy" valueReference="3" description="Moment of inertia about the Y axis through the CG (I_theta)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.01165"/>
    <Float64 name="body.Izz" valueReference="4" description="Moment of inertia about the Z axis through the CG (I_psi)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.009669"/>
    <Float64 name="body.Ixy" valueReference="5" description="Product of inertia integral of x*y dm (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="body.Ixz" valueReference="6" description="Product of inertia integral of x*z dm (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="body.Iyz" valueReference="7" description="Product of inertia integral of y*z dm (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="body.cgHeight" valueReference="8" description="Height d of the CG above the spring tops" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0" max="1" start="0.05761"/>
    <Enumeration name="mount.arrangement" valueReference="9" description="Spring arrangement: 0 explicit (mount.a, mount.b, mount.L), 1-4 the paper&apos;s symmetric layouts" causality="parameter" variability="tunable" initial="exact" declaredType="Arrangement" start="4"/>
    <Float64 name="mount.a" valueReference="10" description="X distance a from the CG to springs 1 and 2 (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.04125"/>
    <Float64 name="mount.b" valueReference="11" description="X distance b from the CG to springs 3 and 4 (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.04125"/>
    <Float64 name="mount.L" valueReference="12" description="Half distance L between the springs in Y (used when mount.arrangement = 0)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.04125"/>
    <Boolean name="mount.gravityStiffness" valueReference="13" description="Include the gravity preload geometric stiffness (K_phiphi, K_thetatheta minus m g d)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Enumeration name="spring.mode" valueReference="14" description="How the spring rates are obtained: 1 design, 2 rates, 3 ratesFromLength" causality="parameter" variability="tunable" initial="exact" declaredType="SpringMode" start="3"/>
    <Float64 name="spring.d" valueReference="15" description="Wire diameter d (Table 4: 0.8 to 2 mm)" causality="parameter" variability="tunable" initial="exact" declaredType="m (mm)" min="0.0008" max="0.002" start="0.0017"/>
    <Float64 name="spring.D" valueReference="16" description="Mean coil diameter D (Table 4: 8 to 20 mm)" causality="parameter" variability="tunable" initial="exact" declaredType="m (mm)" min="0.008" max="0.02" start="0.0122"/>
    <Int32 name="spring.Na" valueReference="17" description="Number of active coils Na (Table 4: 3 to 15)" causality="parameter" variability="tunable" initial="exact" min="3" max="15" start="8"/>
    <Float64 name="spring.xi" valueReference="18" description="Closing index: fractional overrun to closure, F_solid = (1 + xi) m g (Table 4: 0.15 to 20)" causality="parameter" variability="tunable" initial="exact" min="0.15" max="20" start="1.28"/>
    <Enumeration name="spring.material" valueReference="19" description="Wire material: 1 music wire, 2 hard-drawn, 3 chrome-vanadium, 4 chrome-silicon" causality="parameter" variability="tunable" initial="exact" declaredType="Material" start="2"/>
    <Float64 name="spring.K" valueReference="20" description="Axial rate K of one spring (used in the rates modes)" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="10000000" start="4838"/>
    <Float64 name="spring.kLateral" valueReference="21" description="Lateral rate k&apos; of one spring (used in spring.mode = rates)" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="10000000" start="2202.1"/>
    <Float64 name="spring.C1" valueReference="22" description="Chart coefficient C1 of the lateral-rate formula (Harris and Crede; the paper: 1.25)" causality="parameter" variability="tunable" initial="exact" min="0.1" max="100" start="1.25"/>
    <Float64 name="spring.loadedLength" valueReference="23" description="Spring length h_s under the static load (used in spring.mode = ratesFromLength)" causality="parameter" variability="tunable" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.033"/>
    <Enumeration name="damping.model" valueReference="24" description="Damping: 1 none, 2 mount dampers c = beta k, 3 Rayleigh C = alpha M + beta K_springs" causality="parameter" variability="tunable" initial="exact" declaredType="DampingModel" start="2"/>
    <Float64 name="damping.beta" valueReference="25" description="Stiffness-proportional damping coefficient beta" causality="parameter" variability="tunable" initial="exact" declaredType="s (ms)" min="0" max="1" start="0.0015"/>
    <Float64 name="damping.alpha" valueReference="26" description="Mass-proportional damping coefficient alpha (Rayleigh only)" causality="parameter" variability="tunable" initial="exact" declaredType="1/s" min="0" max="1000" start="0"/>
    <Enumeration name="excitation.type" valueReference="27" description="Excitation: 1 crank (piston and unbalance), 2 quadrature test force" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="excitation.amplitude" valueReference="28" description="Amplitude of each quadrature test force (the paper&apos;s Table 2: 20 N)" causality="parameter" variability="fixed" initial="exact" declaredType="N" min="0" max="100000" start="20"/>
    <Float64 name="piston.mass" valueReference="29" description="Reciprocating mass m_p (piston and small end of the rod)" causality="parameter" variability="fixed" initial="exact" declaredType="kg (g)" min="0" max="100" start="0.02258"/>
    <Float64 name="crank.radius" valueReference="30" description="Crank radius r" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.0001" max="1" start="0.01"/>
    <Float64 name="crank.rodLength" valueReference="31" description="Connecting-rod length l (must exceed the crank radius)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.04"/>
    <Float64 name="unbalance.me" valueReference="32" description="Rotating unbalance m_u*epsilon, the counterweight at crank angle + pi" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m" min="0" max="100" start="0.000154"/>
    <Float64 name="force.height" valueReference="33" description="Height l_z of the force point above the CG" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.051"/>
    <Float64 name="sensor.x" valueReference="34" description="Accelerometer position x relative to the CG" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.03236"/>
    <Float64 name="sensor.y" valueReference="35" description="Accelerometer position y relative to the CG" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.03236"/>
    <Float64 name="sensor.z" valueReference="36" description="Accelerometer position z relative to the CG" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.1"/>
    <Float64 name="crank.speed" valueReference="37" description="Crank speed (rotations per second)" causality="input" variability="continuous" declaredType="Hz" min="0" max="500" start="50"/>
    <Float64 name="env.gravity" valueReference="38" description="Gravitational acceleration, for the static spring load m g" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" max="100" start="9.80665"/>
    <Float64 name="shell.mass" valueReference="39" description="Mass m_s of the shell body on the grommets (shell, oil, stator parts not on the springs)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="1000" start="3.2"/>
    <Float64 name="shell.cgX" valueReference="40" description="Shell CG position x relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shell.cgY" valueReference="41" description="Shell CG position y relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shell.cgZ" valueReference="42" description="Shell CG position z relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.06"/>
    <Float64 name="shell.Ixx" valueReference="43" description="Shell moment of inertia about the X axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.024"/>
    <Float64 name="shell.Iyy" valueReference="44" description="Shell moment of inertia about the Y axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.024"/>
    <Float64 name="shell.Izz" valueReference="45" description="Shell moment of inertia about the Z axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.026"/>
    <Float64 name="shell.Ixy" valueReference="46" description="Shell product of inertia integral of x*y dm about its CG (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="shell.Ixz" valueReference="47" description="Shell product of inertia integral of x*z dm about its CG (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="shell.Iyz" valueReference="48" description="Shell product of inertia integral of y*z dm about its CG (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="grommet.x" valueReference="49" description="X distance of the four grommets from B (grommets at (+-x, +-y, z))" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.075"/>
    <Float64 name="grommet.y" valueReference="50" description="Y distance of the four grommets from B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.065"/>
    <Float64 name="grommet.z" valueReference="51" description="Height z of the grommets relative to B (negative: below the spring tops)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="-0.03"/>
    <Float64 name="grommet.kx" valueReference="52" description="Rate of one grommet along X" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="80000"/>
    <Float64 name="grommet.ky" valueReference="53" description="Rate of one grommet along Y" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="80000"/>
    <Float64 name="grommet.kz" valueReference="54" description="Rate of one grommet along Z" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="150000"/>
    <Float64 name="grommet.beta" valueReference="55" description="Stiffness-proportional grommet damping c_g = beta_g k_g (loss factor about 2 pi f beta_g)" causality="parameter" variability="tunable" initial="exact" declaredType="s (ms)" min="0" max="1" start="0.0005"/>
    <Float64 name="shellSensor.x" valueReference="56" description="Shell accelerometer position x relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.09"/>
    <Float64 name="shellSensor.y" valueReference="57" description="Shell accelerometer position y relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shellSensor.z" valueReference="58" description="Shell accelerometer position z relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.1"/>
    <Enumeration name="start.mode" valueReference="59" description="Start at rest (1) or on the periodic steady state of the start speed (2)" causality="parameter" variability="fixed" initial="exact" declaredType="StartMode" start="2"/>
    <Float64 name="rms.startTime" valueReference="60" description="Time from which rms.x, rms.y, rms.z, rms.objective and rms.cabinet.* average their squares" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="derived.spring.K" valueReference="61" description="Axial rate K of one spring" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="N/m"/>
    <Float64 name="derived.spring.kLateral" valueReference="62" description="Lateral rate k&apos; of one spring" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="N/m"/>
    <Float64 name="derived.spring.hs" valueReference="63" description="Spring length under the static load (0 when spring.mode = rates)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.spring.L0" valueReference="64" description="Free length (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.spring.C" valueReference="65" description="Spring index D/d (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.safetyFactor" valueReference="66" description="Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.bucklingMargin" valueReference="67" description="Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.sag" valueReference="68" description="Static sag m g / (4 K)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.mode.f1" valueReference="69" description="Lowest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f2" valueReference="70" description="Second natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f3" valueReference="71" description="Third natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f4" valueReference="72" description="Fourth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f5" valueReference="73" description="Fifth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f6" valueReference="74" description="Sixth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f7" valueReference="75" description="Seventh natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f8" valueReference="76" description="Eighth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f9" valueReference="77" description="Ninth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f10" valueReference="78" description="Tenth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f11" valueReference="79" description="Eleventh natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f12" valueReference="80" description="Highest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="sensor.ax" valueReference="81" description="Sensor acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="sensor.ay" valueReference="82" description="Sensor acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="sensor.az" valueReference="83" description="Sensor acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="cg.ax" valueReference="84" description="CG acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="96"/>
    <Float64 name="cg.ay" valueReference="85" description="CG acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="97"/>
    <Float64 name="cg.az" valueReference="86" description="CG acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="98"/>
    <Float64 name="cg.alphaX" valueReference="87" description="Angular acceleration about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="99"/>
    <Float64 name="cg.alphaY" valueReference="88" description="Angular acceleration about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="100"/>
    <Float64 name="cg.alphaZ" valueReference="89" description="Angular acceleration about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="101"/>
    <Float64 name="cg.x" valueReference="90" description="CG displacement along X from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.y" valueReference="91" description="CG displacement along Y from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.z" valueReference="92" description="CG displacement along Z from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.phi" valueReference="93" description="Rotation about X" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.theta" valueReference="94" description="Rotation about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.psi" valueReference="95" description="Rotation about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.vx" valueReference="96" description="CG velocity along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="90"/>
    <Float64 name="cg.vy" valueReference="97" description="CG velocity along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="91"/>
    <Float64 name="cg.vz" valueReference="98" description="CG velocity along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="92"/>
    <Float64 name="cg.omegaX" valueReference="99" description="Angular velocity about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="93"/>
    <Float64 name="cg.omegaY" valueReference="100" description="Angular velocity about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="94"/>
    <Float64 name="cg.omegaZ" valueReference="101" description="Angular velocity about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="95"/>
    <Float64 name="base.Fx" valueReference="102" description="Force on the shell through the springs along X" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Fy" valueReference="103" description="Force on the shell through the springs along Y" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Fz" valueReference="104" description="Force on the shell through the springs along Z" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Mx" valueReference="105" description="Moment on the shell about the base centre, X" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="base.My" valueReference="106" description="Moment on the shell about the base centre, Y" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="base.Mz" valueReference="107" description="Moment on the shell about the base centre, Z" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.x" valueReference="108" description="Time-average RMS of sensor.ax since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.y" valueReference="109" description="Time-average RMS of sensor.ay since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.z" valueReference="110" description="Time-average RMS of sensor.az since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.objective" valueReference="111" description="The paper&apos;s Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="crank.angle" valueReference="112" description="Crank angle, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="mount.excursion" valueReference="113" description="Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.x" valueReference="114" description="Shell displacement at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.y" valueReference="115" description="Shell displacement at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.z" valueReference="116" description="Shell displacement at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.phi" valueReference="117" description="Shell rotation about X" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.theta" valueReference="118" description="Shell rotation about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.psi" valueReference="119" description="Shell rotation about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.vx" valueReference="120" description="Shell velocity at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="114"/>
    <Float64 name="shell.vy" valueReference="121" description="Shell velocity at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="115"/>
    <Float64 name="shell.vz" valueReference="122" description="Shell velocity at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="116"/>
    <Float64 name="shell.omegaX" valueReference="123" description="Shell angular velocity about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="117"/>
    <Float64 name="shell.omegaY" valueReference="124" description="Shell angular velocity about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="118"/>
    <Float64 name="shell.omegaZ" valueReference="125" description="Shell angular velocity about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="119"/>
    <Float64 name="shellSensor.ax" valueReference="126" description="Shell sensor acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="shellSensor.ay" valueReference="127" description="Shell sensor acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="shellSensor.az" valueReference="128" description="Shell sensor acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="cabinet.Fx" valueReference="129" description="Force into the cabinet through the grommets along X" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Fy" valueReference="130" description="Force into the cabinet through the grommets along Y" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Fz" valueReference="131" description="Force into the cabinet through the grommets along Z" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Mx" valueReference="132" description="Moment into the cabinet about B&apos;s rest position, X" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="cabinet.My" valueReference="133" description="Moment into the cabinet about B&apos;s rest position, Y" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="cabinet.Mz" valueReference="134" description="Moment into the cabinet about B&apos;s rest position, Z" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.Fx" valueReference="135" description="Time-average RMS of cabinet.Fx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Fy" valueReference="136" description="Time-average RMS of cabinet.Fy since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Fz" valueReference="137" description="Time-average RMS of cabinet.Fz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Mx" valueReference="138" description="Time-average RMS of cabinet.Mx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.My" valueReference="139" description="Time-average RMS of cabinet.My since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.Mz" valueReference="140" description="Time-average RMS of cabinet.Mz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.F" valueReference="141" description="sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="crank.speedRate" valueReference="142" description="Rate of crank.speed (connect the drive&apos;s crank.speedRate): the crank&apos;s angular acceleration over 2 pi, which enters the piston and unbalance forces" causality="input" variability="continuous" declaredType="Hz/s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.ax" valueReference="143" description="Shell acceleration at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="120"/>
    <Float64 name="shell.ay" valueReference="144" description="Shell acceleration at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="121"/>
    <Float64 name="shell.az" valueReference="145" description="Shell acceleration at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="122"/>
    <Float64 name="shell.alphaX" valueReference="146" description="Shell angular acceleration about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="123"/>
    <Float64 name="shell.alphaY" valueReference="147" description="Shell angular acceleration about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="124"/>
    <Float64 name="shell.alphaZ" valueReference="148" description="Shell angular acceleration about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="125"/>
    <Float64 name="crank.rotation" valueReference="149" description="Crank angle turned since the start: the continuous state behind crank.angle (which is it modulo 2 pi)" causality="local" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="der(crank.rotation)" valueReference="150" description="Rate of crank.rotation: 2 pi crank.speed" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="149"/>
    <Float64 name="rms.integral.x" valueReference="151" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="rms.integral.y" valueReference="152" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="rms.integral.z" valueReference="153" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="rms.integral.cabinet.Fx" valueReference="154" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Fy" valueReference="155" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Fz" valueReference="156" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Mx" valueReference="157" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="rms.integral.cabinet.My" valueReference="158" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="rms.integral.cabinet.Mz" valueReference="159" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="der(rms.integral.x)" valueReference="160" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="151"/>
    <Float64 name="der(rms.integral.y)" valueReference="161" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="152"/>
    <Float64 name="der(rms.integral.z)" valueReference="162" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="153"/>
    <Float64 name="der(rms.integral.cabinet.Fx)" valueReference="163" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="154"/>
    <Float64 name="der(rms.integral.cabinet.Fy)" valueReference="164" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="155"/>
    <Float64 name="der(rms.integral.cabinet.Fz)" valueReference="165" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="156"/>
    <Float64 name="der(rms.integral.cabinet.Mx)" valueReference="166" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="157"/>
    <Float64 name="der(rms.integral.cabinet.My)" valueReference="167" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="158"/>
    <Float64 name="der(rms.integral.cabinet.Mz)" valueReference="168" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="159"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="81" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="82" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="83" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="84" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="85" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="86" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="87" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="88" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="89" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <Output valueReference="90" dependencies=""/>
    <Output valueReference="91" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="93" dependencies=""/>
    <Output valueReference="94" dependencies=""/>
    <Output valueReference="95" dependencies=""/>
    <Output valueReference="96" dependencies=""/>
    <Output valueReference="97" dependencies=""/>
    <Output valueReference="98" dependencies=""/>
    <Output valueReference="99" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="103" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="104" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="105" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="106" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="107" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="108" dependencies="0 151"/>
    <Output valueReference="109" dependencies="0 152"/>
    <Output valueReference="110" dependencies="0 153"/>
    <Output valueReference="111" dependencies="0 151 152 153"/>
    <Output valueReference="112" dependencies="149"/>
    <Output valueReference="113" dependencies="90 91 92 93 94 95"/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="127" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="128" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="129" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="130" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="131" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="132" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="133" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="134" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="135" dependencies="0 154"/>
    <Output valueReference="136" dependencies="0 155"/>
    <Output valueReference="137" dependencies="0 156"/>
    <Output valueReference="138" dependencies="0 157"/>
    <Output valueReference="139" dependencies="0 158"/>
    <Output valueReference="140" dependencies="0 159"/>
    <Output valueReference="141" dependencies="0 154 155 156"/>
    <Output valueReference="143" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="144" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="145" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="146" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="147" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <Output valueReference="148" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="96" dependencies="96"/>
    <ContinuousStateDerivative valueReference="97" dependencies="97"/>
    <ContinuousStateDerivative valueReference="98" dependencies="98"/>
    <ContinuousStateDerivative valueReference="99" dependencies="99"/>
    <ContinuousStateDerivative valueReference="100" dependencies="100"/>
    <ContinuousStateDerivative valueReference="101" dependencies="101"/>
    <ContinuousStateDerivative valueReference="120" dependencies="120"/>
    <ContinuousStateDerivative valueReference="121" dependencies="121"/>
    <ContinuousStateDerivative valueReference="122" dependencies="122"/>
    <ContinuousStateDerivative valueReference="123" dependencies="123"/>
    <ContinuousStateDerivative valueReference="124" dependencies="124"/>
    <ContinuousStateDerivative valueReference="125" dependencies="125"/>
    <ContinuousStateDerivative valueReference="84" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="85" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="86" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="87" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="88" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="89" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="143" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="144" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="145" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="146" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="147" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="148" dependencies="90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="150" dependencies="37"/>
    <ContinuousStateDerivative valueReference="160" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="161" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="162" dependencies="37 90 91 92 93 94 95 96 97 98 99 100 101 114 115 116 117 118 119 120 121 122 123 124 125 142 149"/>
    <ContinuousStateDerivative valueReference="163" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="164" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="165" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="166" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="167" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <ContinuousStateDerivative valueReference="168" dependencies="114 115 116 117 118 119 120 121 122 123 124 125"/>
    <InitialUnknown valueReference="61" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="62" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="63" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="64" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="65" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="66" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="67" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="68" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55"/>
    <InitialUnknown valueReference="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 142"/>
    <InitialUnknown valueReference="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="108" dependencies=""/>
    <InitialUnknown valueReference="109" dependencies=""/>
    <InitialUnknown valueReference="110" dependencies=""/>
    <InitialUnknown valueReference="111" dependencies=""/>
    <InitialUnknown valueReference="112" dependencies=""/>
    <InitialUnknown valueReference="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59"/>
    <InitialUnknown valueReference="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="135" dependencies=""/>
    <InitialUnknown valueReference="136" dependencies=""/>
    <InitialUnknown valueReference="137" dependencies=""/>
    <InitialUnknown valueReference="138" dependencies=""/>
    <InitialUnknown valueReference="139" dependencies=""/>
    <InitialUnknown valueReference="140" dependencies=""/>
    <InitialUnknown valueReference="141" dependencies=""/>
    <InitialUnknown valueReference="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59"/>
    <InitialUnknown valueReference="149" dependencies=""/>
    <InitialUnknown valueReference="150" dependencies="37"/>
    <InitialUnknown valueReference="151" dependencies=""/>
    <InitialUnknown valueReference="152" dependencies=""/>
    <InitialUnknown valueReference="153" dependencies=""/>
    <InitialUnknown valueReference="154" dependencies=""/>
    <InitialUnknown valueReference="155" dependencies=""/>
    <InitialUnknown valueReference="156" dependencies=""/>
    <InitialUnknown valueReference="157" dependencies=""/>
    <InitialUnknown valueReference="158" dependencies=""/>
    <InitialUnknown valueReference="159" dependencies=""/>
    <InitialUnknown valueReference="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60 142"/>
    <InitialUnknown valueReference="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60 142"/>
    <InitialUnknown valueReference="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60 142"/>
    <InitialUnknown valueReference="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
    <InitialUnknown valueReference="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
    <InitialUnknown valueReference="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
    <InitialUnknown valueReference="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
    <InitialUnknown valueReference="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
    <InitialUnknown valueReference="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 59 60"/>
  </ModelStructure>
</fmiModelDescription>
