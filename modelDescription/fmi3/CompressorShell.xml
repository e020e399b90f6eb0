<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CompressorShell" instantiationToken="{565fdb91-2a19-5a6b-ee9f-35f2145a820f}" description="Shell of a hermetic refrigerator compressor on four rubber grommets to the cabinet: 6-DoF rigid body driven by the load at the base centre, exact linear time integration" generationTool="compressor-suspension build.rs" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CompressorShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CompressorShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
      <DisplayUnit name="kg.cm2" factor="10000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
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
    <Unit name="N2.s">
      <BaseUnit kg="2" m="2" s="-3"/>
    </Unit>
    <Unit name="N2.m2.s">
      <BaseUnit kg="2" m="4" s="-3"/>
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
    <Float64Type name="m (mm)" unit="m" displayUnit="mm"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="s (ms)" unit="s" displayUnit="ms"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="m/s (mm/s)" unit="m/s" displayUnit="mm/s"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="N2.s" unit="N2.s"/>
    <Float64Type name="N2.m2.s" unit="N2.m2.s"/>
    <Float64Type name="N2" unit="N2"/>
    <Float64Type name="N2.m2" unit="N2.m2"/>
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
    <Float64 name="shell.mass" valueReference="1" description="Mass m_s of the shell body on the grommets (shell, oil, stator parts not on the springs)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" min="0.001" max="1000" start="3.2"/>
    <Float64 name="shell.cgX" valueReference="2" description="Shell CG position x relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shell.cgY" valueReference="3" description="Shell CG position y relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shell.cgZ" valueReference="4" description="Shell CG position z relative to the base centre B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.06"/>
    <Float64 name="shell.Ixx" valueReference="5" description="Shell moment of inertia about the X axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.024"/>
    <Float64 name="shell.Iyy" valueReference="6" description="Shell moment of inertia about the Y axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.024"/>
    <Float64 name="shell.Izz" valueReference="7" description="Shell moment of inertia about the Z axis through the shell CG" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000000001" max="100" start="0.026"/>
    <Float64 name="shell.Ixy" valueReference="8" description="Shell product of inertia integral of x*y dm about its CG (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="shell.Ixz" valueReference="9" description="Shell product of inertia integral of x*z dm about its CG (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="shell.Iyz" valueReference="10" description="Shell product of inertia integral of y*z dm about its CG (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="-100" max="100" start="0"/>
    <Float64 name="grommet.x" valueReference="11" description="X distance of the four grommets from B (grommets at (+-x, +-y, z))" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.075"/>
    <Float64 name="grommet.y" valueReference="12" description="Y distance of the four grommets from B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="0.001" max="1" start="0.065"/>
    <Float64 name="grommet.z" valueReference="13" description="Height z of the grommets relative to B (negative: below the spring tops)" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="-0.03"/>
    <Float64 name="grommet.kx" valueReference="14" description="Rate of one grommet along X" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="80000"/>
    <Float64 name="grommet.ky" valueReference="15" description="Rate of one grommet along Y" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="80000"/>
    <Float64 name="grommet.kz" valueReference="16" description="Rate of one grommet along Z" causality="parameter" variability="tunable" initial="exact" declaredType="N/m" min="1" max="1000000000" start="150000"/>
    <Float64 name="grommet.beta" valueReference="17" description="Stiffness-proportional grommet damping c_g = beta_g k_g (loss factor about 2 pi f beta_g)" causality="parameter" variability="tunable" initial="exact" declaredType="s (ms)" min="0" max="1" start="0.0005"/>
    <Float64 name="shellSensor.x" valueReference="18" description="Shell accelerometer position x relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.09"/>
    <Float64 name="shellSensor.y" valueReference="19" description="Shell accelerometer position y relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0"/>
    <Float64 name="shellSensor.z" valueReference="20" description="Shell accelerometer position z relative to B" causality="parameter" variability="fixed" initial="exact" declaredType="m (mm)" min="-1" max="1" start="0.1"/>
    <Float64 name="rms.startTime" valueReference="21" description="Time from which the rms.cabinet.* values average the squared cabinet force and moment" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="derived.mode.f1" valueReference="22" description="Lowest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f2" valueReference="23" description="Second natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f3" valueReference="24" description="Third natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f4" valueReference="25" description="Fourth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f5" valueReference="26" description="Fifth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="derived.mode.f6" valueReference="27" description="Highest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="Hz"/>
    <Float64 name="load.Fx" valueReference="28" description="Force on the shell at B along X (connect base.Fx)" causality="input" variability="continuous" declaredType="N" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="load.Fy" valueReference="29" description="Force on the shell at B along Y (connect base.Fy)" causality="input" variability="continuous" declaredType="N" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="load.Fz" valueReference="30" description="Force on the shell at B along Z (connect base.Fz)" causality="input" variability="continuous" declaredType="N" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="load.Mx" valueReference="31" description="Moment on the shell about B, X (connect base.Mx)" causality="input" variability="continuous" declaredType="N.m" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="load.My" valueReference="32" description="Moment on the shell about B, Y (connect base.My)" causality="input" variability="continuous" declaredType="N.m" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="load.Mz" valueReference="33" description="Moment on the shell about B, Z (connect base.Mz)" causality="input" variability="continuous" declaredType="N.m" min="-1000000000" max="1000000000" start="0"/>
    <Float64 name="shell.x" valueReference="34" description="Shell displacement at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.y" valueReference="35" description="Shell displacement at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.z" valueReference="36" description="Shell displacement at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m (mm)"/>
    <Float64 name="shell.phi" valueReference="37" description="Shell rotation about X" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.theta" valueReference="38" description="Shell rotation about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.psi" valueReference="39" description="Shell rotation about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="shell.vx" valueReference="40" description="Shell velocity at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="34"/>
    <Float64 name="shell.vy" valueReference="41" description="Shell velocity at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="35"/>
    <Float64 name="shell.vz" valueReference="42" description="Shell velocity at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s (mm/s)" derivative="36"/>
    <Float64 name="shell.omegaX" valueReference="43" description="Shell angular velocity about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="37"/>
    <Float64 name="shell.omegaY" valueReference="44" description="Shell angular velocity about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="38"/>
    <Float64 name="shell.omegaZ" valueReference="45" description="Shell angular velocity about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" derivative="39"/>
    <Float64 name="shellSensor.ax" valueReference="46" description="Shell sensor acceleration along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="shellSensor.ay" valueReference="47" description="Shell sensor acceleration along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="shellSensor.az" valueReference="48" description="Shell sensor acceleration along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2"/>
    <Float64 name="cabinet.Fx" valueReference="49" description="Force into the cabinet through the grommets along X" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Fy" valueReference="50" description="Force into the cabinet through the grommets along Y" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Fz" valueReference="51" description="Force into the cabinet through the grommets along Z" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="cabinet.Mx" valueReference="52" description="Moment into the cabinet about B&apos;s rest position, X" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="cabinet.My" valueReference="53" description="Moment into the cabinet about B&apos;s rest position, Y" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="cabinet.Mz" valueReference="54" description="Moment into the cabinet about B&apos;s rest position, Z" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.Fx" valueReference="55" description="Time-average RMS of cabinet.Fx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Fy" valueReference="56" description="Time-average RMS of cabinet.Fy since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Fz" valueReference="57" description="Time-average RMS of cabinet.Fz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="rms.cabinet.Mx" valueReference="58" description="Time-average RMS of cabinet.Mx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.My" valueReference="59" description="Time-average RMS of cabinet.My since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.Mz" valueReference="60" description="Time-average RMS of cabinet.Mz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="rms.cabinet.F" valueReference="61" description="sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="shell.ax" valueReference="62" description="Shell acceleration at B along X" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="40"/>
    <Float64 name="shell.ay" valueReference="63" description="Shell acceleration at B along Y" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="41"/>
    <Float64 name="shell.az" valueReference="64" description="Shell acceleration at B along Z" causality="output" variability="continuous" initial="calculated" declaredType="m/s2" derivative="42"/>
    <Float64 name="shell.alphaX" valueReference="65" description="Shell angular acceleration about X" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="43"/>
    <Float64 name="shell.alphaY" valueReference="66" description="Shell angular acceleration about Y" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="44"/>
    <Float64 name="shell.alphaZ" valueReference="67" description="Shell angular acceleration about Z" causality="output" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="45"/>
    <Float64 name="rms.integral.cabinet.Fx" valueReference="68" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Fy" valueReference="69" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Fz" valueReference="70" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.s"/>
    <Float64 name="rms.integral.cabinet.Mx" valueReference="71" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="rms.integral.cabinet.My" valueReference="72" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="rms.integral.cabinet.Mz" valueReference="73" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2.s"/>
    <Float64 name="der(rms.integral.cabinet.Fx)" valueReference="74" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="68"/>
    <Float64 name="der(rms.integral.cabinet.Fy)" valueReference="75" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="69"/>
    <Float64 name="der(rms.integral.cabinet.Fz)" valueReference="76" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2" derivative="70"/>
    <Float64 name="der(rms.integral.cabinet.Mx)" valueReference="77" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="71"/>
    <Float64 name="der(rms.integral.cabinet.My)" valueReference="78" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="72"/>
    <Float64 name="der(rms.integral.cabinet.Mz)" valueReference="79" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated" declaredType="N2.m2" derivative="73"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="47" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="48" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="49" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="50" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="51" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="52" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="53" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="54" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="55" dependencies="0 68"/>
    <Output valueReference="56" dependencies="0 69"/>
    <Output valueReference="57" dependencies="0 70"/>
    <Output valueReference="58" dependencies="0 71"/>
    <Output valueReference="59" dependencies="0 72"/>
    <Output valueReference="60" dependencies="0 73"/>
    <Output valueReference="61" dependencies="0 68 69 70"/>
    <Output valueReference="62" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="63" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="64" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="65" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="66" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <Output valueReference="67" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="40" dependencies="40"/>
    <ContinuousStateDerivative valueReference="41" dependencies="41"/>
    <ContinuousStateDerivative valueReference="42" dependencies="42"/>
    <ContinuousStateDerivative valueReference="43" dependencies="43"/>
    <ContinuousStateDerivative valueReference="44" dependencies="44"/>
    <ContinuousStateDerivative valueReference="45" dependencies="45"/>
    <ContinuousStateDerivative valueReference="62" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="63" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="64" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="65" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="66" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="67" dependencies="28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="74" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="75" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="76" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="77" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="78" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <ContinuousStateDerivative valueReference="79" dependencies="34 35 36 37 38 39 40 41 42 43 44 45"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="34" dependencies=""/>
    <InitialUnknown valueReference="35" dependencies=""/>
    <InitialUnknown valueReference="36" dependencies=""/>
    <InitialUnknown valueReference="37" dependencies=""/>
    <InitialUnknown valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="39" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="49" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies=""/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="53" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies=""/>
    <InitialUnknown valueReference="55" dependencies=""/>
    <InitialUnknown valueReference="56" dependencies=""/>
    <InitialUnknown valueReference="57" dependencies=""/>
    <InitialUnknown valueReference="58" dependencies=""/>
    <InitialUnknown valueReference="59" dependencies=""/>
    <InitialUnknown valueReference="60" dependencies=""/>
    <InitialUnknown valueReference="61" dependencies=""/>
    <InitialUnknown valueReference="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 28 29 30 31 32 33"/>
    <InitialUnknown valueReference="68" dependencies=""/>
    <InitialUnknown valueReference="69" dependencies=""/>
    <InitialUnknown valueReference="70" dependencies=""/>
    <InitialUnknown valueReference="71" dependencies=""/>
    <InitialUnknown valueReference="72" dependencies=""/>
    <InitialUnknown valueReference="73" dependencies=""/>
    <InitialUnknown valueReference="74" dependencies=""/>
    <InitialUnknown valueReference="75" dependencies=""/>
    <InitialUnknown valueReference="76" dependencies=""/>
    <InitialUnknown valueReference="77" dependencies=""/>
    <InitialUnknown valueReference="78" dependencies=""/>
    <InitialUnknown valueReference="79" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
