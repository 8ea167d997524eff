<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RoadProfile" guid="{0a560074-4057-5fa3-8eee-dfb4a538b9ec}" description="A longitudinal road profile (CSV in resources/, or a wheel track of an OpenCRG surface) played as the height at the input distance, with VehicleRide's rules" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="road-profile-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RoadProfile" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ProfileSource" description="What RoadProfile plays">
      <Enumeration>
        <Item name="Table" value="1" description="The CSV table profile.file names"/>
        <Item name="OpenCRG" value="2" description="A wheel track of the OpenCRG surface crg.file names"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="CrgBorderMode" description="OpenCRG surface beyond its data in u">
      <Enumeration>
        <Item name="Keep" value="1" description="The height at the nearest end"/>
        <Item name="Repeat" value="2" description="The data repeated end to end"/>
        <Item name="Reflect" value="3" description="The data mirrored at its ends"/>
        <Item name="Zero" value="4" description="Height 0"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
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
    <ScalarVariable name="profile.startDistance" valueReference="2" description="Distance of the profile's first row (before it, the first height); OpenCRG: of the data's first u" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile.endDistance" valueReference="3" description="Distance of the profile's last row (past it, the last height); OpenCRG: of the data's last u" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile.source" valueReference="1" description="What height plays: Table (the CSV profile.file names) or OpenCRG (a wheel track of the crg.file surface)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileSource" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="profile.sourceCode" valueReference="2" description="profile.source as an Integer, for importers without Enumerations: 1 Table, 2 OpenCRG" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="crg.file" valueReference="1" description="OpenCRG file: an absolute path, a file: URI or a name in the FMU's resources folder; &quot;&quot; = the shipped Belgian block (opencrg/belgian_block.crg)" causality="parameter" variability="fixed" initial="exact">
      <String start="opencrg/belgian_block.crg"/>
    </ScalarVariable>
    <ScalarVariable name="crg.fileIndex" valueReference="3" description="The OpenCRG file by number, for importers that drop String parameters: 1 = opencrg/belgian_block.crg (in resources/), 0 = the file crg.file names; setting 1 sets crg.file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="crg.v" valueReference="4" description="Lateral position of the wheel track on the OpenCRG surface, left +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="crg.uStart" valueReference="5" description="u at distance 0 on the OpenCRG surface; unset: the data set's first u (730 m for the shipped Belgian block)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="730"/>
    </ScalarVariable>
    <ScalarVariable name="crg.borderMode" valueReference="4" description="Beyond the OpenCRG data in u: Keep (the last value), Repeat (end to end), Reflect, Zero" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CrgBorderMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="crg.borderModeCode" valueReference="5" description="crg.borderMode as an Integer, for importers without Enumerations: 1 Keep, 2 Repeat, 3 Reflect, 4 Zero" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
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
