<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RoadProfile" guid="{27bacc78-bbe8-5ad1-826d-7349d727a93a}" description="A longitudinal road profile (CSV in resources/) played as the height at the input distance, with VehicleRide's interpolation rule" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="road-profile-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RoadProfile" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <ScalarVariable name="profile.file" valueReference="0" description="CSV file of the profile (distance m, height m): a name in the FMU's resources folder or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <String start="iso8608-class-c.csv"/>
    </ScalarVariable>
    <ScalarVariable name="profile.fileIndex" valueReference="0" description="The profile by number, for importers that drop String parameters: 1 = iso8608-class-c.csv, 2 = bump.csv (in resources/), 0 = the file profile.file names; setting 1 or 2 sets profile.file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="0" description="Distance travelled along the profile" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="height" valueReference="1" description="Road height at the input distance" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile.startDistance" valueReference="2" description="Distance of the profile's first row (before it, the first height)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile.endDistance" valueReference="3" description="Distance of the profile's last row (past it, the last height)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
