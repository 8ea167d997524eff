<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DriveCycle" guid="{cbc6b05c-671e-5e03-b77d-47fb385e5f0c}" description="Vehicle speed over time from a table (CSV in resources/), with its exact distance" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="drive-cycle-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DriveCycle" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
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
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="cycle.file" valueReference="0" description="CSV file of the cycle (time s, speed m/s): a name in the FMU's resources folder or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <String start="accelerate-cruise-brake.csv"/>
    </ScalarVariable>
    <ScalarVariable name="cycle.fileIndex" valueReference="0" description="The cycle by number, for importers that drop String parameters: 1 = accelerate-cruise-brake.csv, 2 = braking.csv, 3 = constant-60kmh.csv (in resources/), 0 = the file cycle.file names; setting 1 to 3 sets cycle.file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="0" description="Vehicle speed, linear in time between the table's rows" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="1" description="Distance since the start time: the exact integral of the speed" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration" valueReference="2" description="Slope of the current segment of the speed table" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
