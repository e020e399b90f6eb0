<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CompressorDrive" instantiationToken="{386e5faf-572f-f8bf-8ce9-7ad80737c82e}" description="Drive of a hermetic refrigerator compressor: the thermostat&apos;s on/off cycle as crank speed (start ramp, running, exponential coast-down), with its time derivative" generationTool="compressor-suspension build.rs" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CompressorDrive" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CompressorDrive" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="s (ms)" unit="s" displayUnit="ms"/>
    <Float64Type name="Hz/s" unit="Hz/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, failed steps"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logCalls" description="the name of every FMI call on an instance (debug)"/>
    <Category name="logEvents" description="time events of Model Exchange (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="9" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="drive.nominalSpeed" valueReference="1" description="Crank speed the motor runs at while switched on" causality="parameter" variability="fixed" initial="exact" declaredType="Hz" min="0" max="500" start="50"/>
    <Float64 name="drive.rampTime" valueReference="2" description="Duration of the linear start ramp from standstill to the nominal speed" causality="parameter" variability="fixed" initial="exact" declaredType="s (ms)" min="0.001" max="60" start="0.2"/>
    <Float64 name="drive.onTime" valueReference="3" description="Time from switch-on to switch-off in each thermostat cycle (start ramp included)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.001" max="1000000" start="6"/>
    <Float64 name="drive.offTime" valueReference="4" description="Time from switch-off to the next switch-on in each thermostat cycle" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0.001" max="1000000" start="3"/>
    <Float64 name="drive.coastTimeConstant" valueReference="5" description="Time constant of the exponential coast-down after switch-off" causality="parameter" variability="fixed" initial="exact" declaredType="s (ms)" min="0.001" max="60" start="0.1"/>
    <Int32 name="drive.cycles" valueReference="6" description="Number of on/off cycles; after the last switch-off the crank coasts to rest" causality="parameter" variability="fixed" initial="exact" min="1" max="1000000" start="1"/>
    <Float64 name="crank.speed" valueReference="7" description="Crank speed of the thermostat cycle (connect to the compressor&apos;s crank.speed input)" causality="output" variability="continuous" initial="calculated" declaredType="Hz"/>
    <Float64 name="crank.speedRate" valueReference="8" description="Time derivative of crank.speed (right-continuous at the switches; connect to the compressor&apos;s crank.speedRate input)" causality="output" variability="continuous" initial="calculated" declaredType="Hz/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="0"/>
    <Output valueReference="8" dependencies="0"/>
    <InitialUnknown valueReference="7" dependencies="1 2 3 4 5 6"/>
    <InitialUnknown valueReference="8" dependencies="1 2 3 4 5 6"/>
  </ModelStructure>
</fmiModelDescription>
