<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{67f40ecd-1fed-57c1-a2b7-69697efef164}" description="Damped mass-spring oscillator m x'' + c x' + k x = F, stepped by its exact solution" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="oscillator-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log events: state changes, initialization, steps"/>
    <Category name="logStatusWarning" description="Log messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Log messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Log messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Log messages with status fmi2Fatal"/>
    <Category name="logAll" description="Log all messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" description="Mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="1" description="Spring stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="2" description="Viscous damping, below critical" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="3" description="Position at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="4" description="Velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="force" valueReference="5" description="Applied force, held over each communication step" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="6" description="Position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="7" description="Velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="8" description="Acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
