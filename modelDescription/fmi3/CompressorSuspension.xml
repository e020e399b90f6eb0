<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CompressorSuspension" instantiationToken="{92671a96-b67d-f8a9-e385-8f6f21c8c1f8}" description="Hermetic refrigerator compressor on four helical springs: 6-DoF rigid body, slider-crank and unbalance excitation, the shell motion at the base centre as an input (zero: a rigid shell), exact linear time integration" generationTool="compressor-suspension build.rs" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CompressorSuspension" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CompressorSuspension" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="m2/s4">
      <BaseUnit m="2" s="-4"/>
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
    <Float64Type name="m2/s4" unit="m2/s4"/>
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
    <Enumeration name="start.mode" valueReference="39" description="Start at rest (1) or on the periodic steady state of the start speed (2)" causality="parameter" variability="fixed" initial="exact" declaredType="StartMode" start="2"/>
    <Float64 name="rms.startTime" valueReference="40" description="Time from which rms.x, rms.y, rms.z and rms.objective average the squared acceleration" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="derived.spring.K" valueReference="41" description="Axial rate K of one spring" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="N/m"/>
    <Float64 name="derived.spring.kLateral" valueReference="42" description="Lateral rate k&apos; of one spring" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="N/m"/>
    <Float64 name="derived.spring.hs" valueReference="43" description="Spring length under the static load (0 when spring.mode = rates)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.spring.L0" valueReference="44" description="Free length (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.spring.C" valueReference="45" description="Spring index D/d (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.safetyFactor" valueReference="46" description="Static safety factor at solid S_sy/tau_s (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.bucklingMargin" valueReference="47" description="Buckling margin 1 - L0/L0_critical, negative may buckle (0 unless spring.mode = design)" causality="calculatedParameter" variability="tunable" initial="calculated"/>
    <Float64 name="derived.spring.sag" valueReference="48" description="Static sag m g / (4 K)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="derived.mode.f1" valueReference="49" description="Lowest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f2" valueReference="50" description="Second natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f3" valueReference="51" description="Third natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f4" valueReference="52" description="Fourth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f5" valueReference="53" description="Fifth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f6" valueReference="54" description="Highest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="sensor.ax" valueReference="55" description="Sensor acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="sensor.ay" valueReference="56" description="Sensor acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="sensor.az" valueReference="57" description="Sensor acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="cg.ax" valueReference="58" description="CG acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="70"/>
    <Float64 name="cg.ay" valueReference="59" description="CG acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="71"/>
    <Float64 name="cg.az" valueReference="60" description="CG acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="72"/>
    <Float64 name="cg.alphaX" valueReference="61" description="Angular acceleration about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="73"/>
    <Float64 name="cg.alphaY" valueReference="62" description="Angular acceleration about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="74"/>
    <Float64 name="cg.alphaZ" valueReference="63" description="Angular acceleration about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="75"/>
    <Float64 name="cg.x" valueReference="64" description="CG displacement along X from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.y" valueReference="65" description="CG displacement along Y from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.z" valueReference="66" description="CG displacement along Z from static equilibrium" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="cg.phi" valueReference="67" description="Rotation about X" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.theta" valueReference="68" description="Rotation about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.psi" valueReference="69" description="Rotation about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="cg.vx" valueReference="70" description="CG velocity along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="64"/>
    <Float64 name="cg.vy" valueReference="71" description="CG velocity along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="65"/>
    <Float64 name="cg.vz" valueReference="72" description="CG velocity along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="66"/>
    <Float64 name="cg.omegaX" valueReference="73" description="Angular velocity about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="67"/>
    <Float64 name="cg.omegaY" valueReference="74" description="Angular velocity about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="68"/>
    <Float64 name="cg.omegaZ" valueReference="75" description="Angular velocity about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="69"/>
    <Float64 name="base.Fx" valueReference="76" description="Force on the shell through the springs along X" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Fy" valueReference="77" description="Force on the shell through the springs along Y" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Fz" valueReference="78" description="Force on the shell through the springs along Z" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="base.Mx" valueReference="79" description="Moment on the shell about the base centre, X" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="base.My" valueReference="80" description="Moment on the shell about the base centre, Y" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="base.Mz" valueReference="81" description="Moment on the shell about the base centre, Z" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.x" valueReference="82" description="Time-average RMS of sensor.ax since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.y" valueReference="83" description="Time-average RMS of sensor.ay since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.z" valueReference="84" description="Time-average RMS of sensor.az since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="rms.objective" valueReference="85" description="The paper&apos;s Eq. 17 objective sqrt(rms.x^2 + rms.y^2 + rms.z^2)" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="crank.angle" valueReference="86" description="Crank angle, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="mount.excursion" valueReference="87" description="Largest displacement of a spring top from static equilibrium (compare with the clearance to the shell)" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.x" valueReference="88" description="Shell displacement at B along X" causality="input" variability="continuous" declaredType="m (mm)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.y" valueReference="89" description="Shell displacement at B along Y" causality="input" variability="continuous" declaredType="m (mm)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.z" valueReference="90" description="Shell displacement at B along Z" causality="input" variability="continuous" declaredType="m (mm)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.phi" valueReference="91" description="Shell rotation about X" causality="input" variability="continuous" declaredType="rad (deg)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.theta" valueReference="92" description="Shell rotation about Y" causality="input" variability="continuous" declaredType="rad (deg)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.psi" valueReference="93" description="Shell rotation about Z" causality="input" variability="continuous" declaredType="rad (deg)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.vx" valueReference="94" description="Shell velocity at B along X" causality="input" variability="continuous" declaredType="m/s (mm/s)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.vy" valueReference="95" description="Shell velocity at B along Y" causality="input" variability="continuous" declaredType="m/s (mm/s)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.vz" valueReference="96" description="Shell velocity at B along Z" causality="input" variability="continuous" declaredType="m/s (mm/s)" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.omegaX" valueReference="97" description="Shell angular velocity about X" causality="input" variability="continuous" declaredType="rad/s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.omegaY" valueReference="98" description="Shell angular velocity about Y" causality="input" variability="continuous" declaredType="rad/s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.omegaZ" valueReference="99" description="Shell angular velocity about Z" causality="input" variability="continuous" declaredType="rad/s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="crank.speedRate" valueReference="100" description="Rate of crank.speed (connect the drive&apos;s crank.speedRate): the crank&apos;s angular acceleration over 2 pi, which enters the piston and unbalance forces" causality="input" variability="continuous" declaredType="Hz/s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="crank.rotation" valueReference="101" description="Crank angle turned since the start: the continuous state behind crank.angle (which is it modulo 2 pi)" causality="local" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="der(crank.rotation)" valueReference="102" description="Rate of crank.rotation: 2 pi crank.speed" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="101"/>
    <Float64 name="rms.integral.x" valueReference="103" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="rms.integral.y" valueReference="104" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="rms.integral.z" valueReference="105" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="m2/s3"/>
    <Float64 name="der(rms.integral.x)" valueReference="106" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="103"/>
    <Float64 name="der(rms.integral.y)" valueReference="107" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="104"/>
    <Float64 name="der(rms.integral.z)" valueReference="108" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="m2/s4" derivative="105"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="55" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="56" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="57" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="58" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="59" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="60" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="61" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="62" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="63" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <Output valueReference="64" dependencies=""/>
    <Output valueReference="65" dependencies=""/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="71" dependencies=""/>
    <Output valueReference="72" dependencies=""/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="77" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="78" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="79" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="80" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="81" dependencies="64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <Output valueReference="82" dependencies="0 103"/>
    <Output valueReference="83" dependencies="0 104"/>
    <Output valueReference="84" dependencies="0 105"/>
    <Output valueReference="85" dependencies="0 103 104 105"/>
    <Output valueReference="86" dependencies="101"/>
    <Output valueReference="87" dependencies="64 65 66 67 68 69"/>
    <ContinuousStateDerivative valueReference="70" dependencies="70"/>
    <ContinuousStateDerivative valueReference="71" dependencies="71"/>
    <ContinuousStateDerivative valueReference="72" dependencies="72"/>
    <ContinuousStateDerivative valueReference="73" dependencies="73"/>
    <ContinuousStateDerivative valueReference="74" dependencies="74"/>
    <ContinuousStateDerivative valueReference="75" dependencies="75"/>
    <ContinuousStateDerivative valueReference="58" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="59" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="60" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="61" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="62" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="63" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="102" dependencies="37"/>
    <ContinuousStateDerivative valueReference="106" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="107" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <ContinuousStateDerivative valueReference="108" dependencies="37 64 65 66 67 68 69 70 71 72 73 74 75 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="41" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="42" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="43" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="44" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="45" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="46" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="47" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="48" dependencies="1 2 3 4 5 6 7 8 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 38"/>
    <InitialUnknown valueReference="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39 88 89 90 91 92 93 94 95 96 97 98 99"/>
    <InitialUnknown valueReference="82" dependencies=""/>
    <InitialUnknown valueReference="83" dependencies=""/>
    <InitialUnknown valueReference="84" dependencies=""/>
    <InitialUnknown valueReference="85" dependencies=""/>
    <InitialUnknown valueReference="86" dependencies=""/>
    <InitialUnknown valueReference="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 37 38 39"/>
    <InitialUnknown valueReference="101" dependencies=""/>
    <InitialUnknown valueReference="102" dependencies="37"/>
    <InitialUnknown valueReference="103" dependencies=""/>
    <InitialUnknown valueReference="104" dependencies=""/>
    <InitialUnknown valueReference="105" dependencies=""/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
  </ModelStructure>
</fmiModelDescription>
