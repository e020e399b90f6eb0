<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CompressorDrive" guid="{b897c2ee-fca4-64ea-aa64-26cc025b4f87}" description="Drive of a hermetic refrigerator compressor: the thermostat&apos;s on/off cycle as crank speed (start ramp, running, exponential coast-down), with its time derivative" generationTool="compressor-suspension build.rs" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CompressorDrive" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" completedIntegratorStepNotNeeded="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CompressorDrive" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz/s">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, failed steps"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logCalls" description="the name of every FMI call on an instance (debug)"/>
    <Category name="logEvents" description="time events of Model Exchange (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="9" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.nominalSpeed" valueReference="1" description="Crank speed the motor runs at while switched on" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="500" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="drive.rampTime" valueReference="2" description="Duration of the linear start ramp from standstill to the nominal speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.001" max="60" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="drive.onTime" valueReference="3" description="Time from switch-on to switch-off in each thermostat cycle (start ramp included)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1000000" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="drive.offTime" valueReference="4" description="Time from switch-off to the next switch-on in each thermostat cycle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1000000" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="drive.coastTimeConstant" valueReference="5" description="Time constant of the exponential coast-down after switch-off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.001" max="60" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="drive.cycles" valueReference="6" description="Number of on/off cycles; after the last switch-off the crank coasts to rest" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="crank.speed" valueReference="7" description="Crank speed of the thermostat cycle (connect to the compressor&apos;s crank.speed input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="crank.speedRate" valueReference="8" description="Time derivative of crank.speed (right-continuous at the switches; connect to the compressor&apos;s crank.speedRate input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Hz/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1"/>
      <Unknown index="9" dependencies="1"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="2 3 4 5 6 7"/>
      <Unknown index="9" dependencies="2 3 4 5 6 7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
