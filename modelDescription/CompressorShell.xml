<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CompressorShell" guid="{b7862a5f-3301-e902-1204-ba3daa3f5cc7}" description="Shell of a hermetic refrigerator compressor on four rubber grommets to the cabinet: 6-DoF rigid body driven by the load at the base centre, exact linear time integration" generationTool="compressor-suspension build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CompressorShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CompressorShell" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="shell.mass" valueReference="1" description="Mass m_s of the shell body on the grommets (shell, oil, stator parts not on the springs)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000" start="3.2"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgX" valueReference="2" description="Shell CG position x relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgY" valueReference="3" description="Shell CG position y relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.cgZ" valueReference="4" description="Shell CG position z relative to the base centre B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixx" valueReference="5" description="Shell moment of inertia about the X axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Iyy" valueReference="6" description="Shell moment of inertia about the Y axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Izz" valueReference="7" description="Shell moment of inertia about the Z axis through the shell CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000000001" max="100" start="0.026"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixy" valueReference="8" description="Shell product of inertia integral of x*y dm about its CG (the tensor holds -Ixy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Ixz" valueReference="9" description="Shell product of inertia integral of x*z dm about its CG (the tensor holds -Ixz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.Iyz" valueReference="10" description="Shell product of inertia integral of y*z dm about its CG (the tensor holds -Iyz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.x" valueReference="11" description="X distance of the four grommets from B (grommets at (+-x, +-y, z))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.075"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.y" valueReference="12" description="Y distance of the four grommets from B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.065"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.z" valueReference="13" description="Height z of the grommets relative to B (negative: below the spring tops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.kx" valueReference="14" description="Rate of one grommet along X" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="80000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.ky" valueReference="15" description="Rate of one grommet along Y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="80000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.kz" valueReference="16" description="Rate of one grommet along Z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="1" max="1000000000" start="150000"/>
    </ScalarVariable>
    <ScalarVariable name="grommet.beta" valueReference="17" description="Stiffness-proportional grommet damping c_g = beta_g k_g (loss factor about 2 pi f beta_g)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.x" valueReference="18" description="Shell accelerometer position x relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.y" valueReference="19" description="Shell accelerometer position y relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.z" valueReference="20" description="Shell accelerometer position z relative to B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rms.startTime" valueReference="21" description="Time from which the rms.cabinet.* values average the squared cabinet force and moment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f1" valueReference="22" description="Lowest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f2" valueReference="23" description="Second natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f3" valueReference="24" description="Third natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f4" valueReference="25" description="Fourth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f5" valueReference="26" description="Fifth natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="derived.mode.f6" valueReference="27" description="Highest natural frequency" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="load.Fx" valueReference="28" description="Force on the shell at B along X (connect base.Fx)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.Fy" valueReference="29" description="Force on the shell at B along Y (connect base.Fy)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.Fz" valueReference="30" description="Force on the shell at B along Z (connect base.Fz)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.Mx" valueReference="31" description="Moment on the shell about B, X (connect base.Mx)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.My" valueReference="32" description="Moment on the shell about B, Y (connect base.My)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.Mz" valueReference="33" description="Moment on the shell about B, Z (connect base.Mz)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shell.x" valueReference="34" description="Shell displacement at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.y" valueReference="35" description="Shell displacement at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.z" valueReference="36" description="Shell displacement at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="shell.phi" valueReference="37" description="Shell rotation about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.theta" valueReference="38" description="Shell rotation about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.psi" valueReference="39" description="Shell rotation about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vx" valueReference="40" description="Shell velocity at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vy" valueReference="41" description="Shell velocity at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="shell.vz" valueReference="42" description="Shell velocity at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaX" valueReference="43" description="Shell angular velocity about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaY" valueReference="44" description="Shell angular velocity about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="shell.omegaZ" valueReference="45" description="Shell angular velocity about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="40"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.ax" valueReference="46" description="Shell sensor acceleration along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.ay" valueReference="47" description="Shell sensor acceleration along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="shellSensor.az" valueReference="48" description="Shell sensor acceleration along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fx" valueReference="49" description="Force into the cabinet through the grommets along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fy" valueReference="50" description="Force into the cabinet through the grommets along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Fz" valueReference="51" description="Force into the cabinet through the grommets along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Mx" valueReference="52" description="Moment into the cabinet about B&apos;s rest position, X" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.My" valueReference="53" description="Moment into the cabinet about B&apos;s rest position, Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="cabinet.Mz" valueReference="54" description="Moment into the cabinet about B&apos;s rest position, Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fx" valueReference="55" description="Time-average RMS of cabinet.Fx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fy" valueReference="56" description="Time-average RMS of cabinet.Fy since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Fz" valueReference="57" description="Time-average RMS of cabinet.Fz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Mx" valueReference="58" description="Time-average RMS of cabinet.Mx since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.My" valueReference="59" description="Time-average RMS of cabinet.My since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.Mz" valueReference="60" description="Time-average RMS of cabinet.Mz since rms.startTime, exact over each step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rms.cabinet.F" valueReference="61" description="sqrt(rms.cabinet.Fx^2 + rms.cabinet.Fy^2 + rms.cabinet.Fz^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="shell.ax" valueReference="62" description="Shell acceleration at B along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="41"/>
    </ScalarVariable>
    <ScalarVariable name="shell.ay" valueReference="63" description="Shell acceleration at B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="42"/>
    </ScalarVariable>
    <ScalarVariable name="shell.az" valueReference="64" description="Shell acceleration at B along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaX" valueReference="65" description="Shell angular acceleration about X" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="44"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaY" valueReference="66" description="Shell angular acceleration about Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="shell.alphaZ" valueReference="67" description="Shell angular acceleration about Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fx" valueReference="68" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fy" valueReference="69" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Fz" valueReference="70" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Mx" valueReference="71" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.My" valueReference="72" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="rms.integral.cabinet.Mz" valueReference="73" description="Integral of the square of the output its name follows, since rms.startTime: the continuous state behind the running RMS" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2.s"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fx)" valueReference="74" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="69"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fy)" valueReference="75" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Fz)" valueReference="76" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Mx)" valueReference="77" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="72"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.My)" valueReference="78" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="der(rms.integral.cabinet.Mz)" valueReference="79" description="Rate of the square integral: the squared output after rms.startTime, 0 before" causality="local" variability="continuous" initial="calculated">
      <Real unit="N2.m2" derivative="74"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="48" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="49" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="50" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="51" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="52" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="53" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="54" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="55" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="56" dependencies="1 69"/>
      <Unknown index="57" dependencies="1 70"/>
      <Unknown index="58" dependencies="1 71"/>
      <Unknown index="59" dependencies="1 72"/>
      <Unknown index="60" dependencies="1 73"/>
      <Unknown index="61" dependencies="1 74"/>
      <Unknown index="62" dependencies="1 69 70 71"/>
      <Unknown index="63" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="64" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="65" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="66" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="67" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="68" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
    </Outputs>
    <Derivatives>
      <Unknown index="41" dependencies="41"/>
      <Unknown index="42" dependencies="42"/>
      <Unknown index="43" dependencies="43"/>
      <Unknown index="44" dependencies="44"/>
      <Unknown index="45" dependencies="45"/>
      <Unknown index="46" dependencies="46"/>
      <Unknown index="63" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="64" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="65" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="66" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="67" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="68" dependencies="29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="75" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="76" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="77" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="78" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="79" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
      <Unknown index="80" dependencies="35 36 37 38 39 40 41 42 43 44 45 46"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 29 30 31 32 33 34"/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="64" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="65" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="66" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="67" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34"/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
