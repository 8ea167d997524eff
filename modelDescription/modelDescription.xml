<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="VehicleRide" guid="{5f151363-337d-5bf9-9890-63738c679f5b}" description="5-DOF half vehicle (body bounce and pitch, engine on mounts, front and rear axles) on an ISO 8608 random road with engine excitation" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="vehicle-ride 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VehicleRide" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/m" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="bar" factor="1e-5"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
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
    <Unit name="rpm">
      <BaseUnit factor="0.016666666666666666" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="RoadClass" description="ISO 8608 road class">
      <Enumeration>
        <Item name="A" value="1" description="Gd(n0) = 16e-6 m3"/>
        <Item name="B" value="2" description="Gd(n0) = 64e-6 m3"/>
        <Item name="C" value="3" description="Gd(n0) = 256e-6 m3"/>
        <Item name="D" value="4" description="Gd(n0) = 1024e-6 m3"/>
        <Item name="E" value="5" description="Gd(n0) = 4096e-6 m3"/>
        <Item name="F" value="6" description="Gd(n0) = 16384e-6 m3"/>
        <Item name="G" value="7" description="Gd(n0) = 65536e-6 m3"/>
        <Item name="H" value="8" description="Gd(n0) = 262144e-6 m3"/>
        <Item name="Custom" value="9" description="Gd(n0) = road.roughness"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ComfortReaction" description="ISO 2631-1 Annex C comfort reactions">
      <Enumeration>
        <Item name="NotUncomfortable" value="1" description="below 0.315 m/s2"/>
        <Item name="ALittleUncomfortable" value="2" description="0.315 to 0.63 m/s2 (here up to 0.561)"/>
        <Item name="FairlyUncomfortable" value="3" description="0.5 to 1 m/s2 (here 0.561 to 0.894)"/>
        <Item name="Uncomfortable" value="4" description="0.8 to 1.6 m/s2 (here 0.894 to 1.414)"/>
        <Item name="VeryUncomfortable" value="5" description="1.25 to 2.5 m/s2 (here 1.414 to 2.236)"/>
        <Item name="ExtremelyUncomfortable" value="6" description="above 2 m/s2 (here from 2.236)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadGenerator" description="Road profile generator">
      <Enumeration>
        <Item name="Spectral" value="1" description="Random-phase cosine sum (inverse FFT) on the band"/>
        <Item name="Harmonic" value="2" description="One sine per 1/3-octave band (third source paper)"/>
        <Item name="Wiener" value="3" description="Wiener process, optionally with a cut-off (first source paper)"/>
        <Item name="External" value="4" description="Front height from road.heightInput; rear replays it one wheelbase later"/>
        <Item name="OpenCRG" value="5" description="A wheel track of an ASAM OpenCRG surface (road.crg.*); rear a wheelbase behind"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TireEnveloping" description="How the tyre sees the road">
      <Enumeration>
        <Item name="PointContact" value="1" description="The road height under the wheel centre"/>
        <Item name="TandemCam" value="2" description="The mean height of two super-elliptical cams resting on the road (Schmeitz 2004)"/>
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
    <ScalarVariable name="body.mass" valueReference="1" description="Sprung mass without the engine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1013"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchInertia" valueReference="2" description="Body pitch inertia about its CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1670"/>
    </ScalarVariable>
    <ScalarVariable name="engine.mass" valueReference="3" description="Engine (powertrain) mass on its mounts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="160"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.mass" valueReference="4" description="Front unsprung mass (whole axle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="85"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.mass" valueReference="5" description="Rear unsprung mass (whole axle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.frontAxle" valueReference="6" description="Body CG to front axle, ahead (positive)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.19"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.rearAxle" valueReference="7" description="Body CG to rear axle, behind (positive)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.41"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.engineMount" valueReference="8" description="Body CG to the engine-mount resultant, ahead positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.29"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.seat" valueReference="9" description="Body CG to the driver-seat base, ahead positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.stiffness" valueReference="10" description="Front suspension wheel rate (whole axle)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="45000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.stiffness" valueReference="11" description="Rear suspension wheel rate (whole axle)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="36000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.damping" valueReference="12" description="Front damping (whole axle)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" start="3400"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.damping" valueReference="13" description="Rear damping (whole axle)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" start="2500"/>
    </ScalarVariable>
    <ScalarVariable name="engine.mountStiffness" valueReference="14" description="Engine mount stiffness (all mounts)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="510000"/>
    </ScalarVariable>
    <ScalarVariable name="engine.mountDamping" valueReference="15" description="Engine mount damping (all mounts)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="engine.speed" valueReference="16" description="Crank speed" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rpm" min="0" start="750"/>
    </ScalarVariable>
    <ScalarVariable name="engine.unbalance" valueReference="17" description="Unbalance U in P = U w^2 cos(w t), w = 2 pi order speed/60; 0 switches the engine excitation off" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m" min="0" start="0.00645"/>
    </ScalarVariable>
    <ScalarVariable name="tire.pressure" valueReference="18" description="Inflation pressure; sets the tyre stiffness by Rhyne's law k[kgf/mm] = 0.00028 p[kPa] sqrt(W[mm] D[mm]) + 3.45" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="MPa" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="tire.width" valueReference="19" description="Tyre section width, for the stiffness law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.195"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rimDiameter" valueReference="20" description="Rim diameter, for the stiffness law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.381"/>
    </ScalarVariable>
    <ScalarVariable name="tire.damping" valueReference="21" description="Tyre damping per axle (0 by default: with a white road velocity it makes axle accelerations unbounded)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.aspectRatio" valueReference="40" description="Sidewall height / section width (65 for a 195/65R15): unloaded radius r0 = rimDiameter/2 + aspectRatio width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.65"/>
    </ScalarVariable>
    <ScalarVariable name="tire.cam.lengthRatio" valueReference="41" description="Half-length a_e of each enveloping cam over r0 (MF-Swift ELLIPS_LENGTH; documentation: model/tyre.md#parameters-and-their-sources)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.cam.heightRatio" valueReference="42" description="Half-height b_e of each enveloping cam over r0 (MF-Swift ELLIPS_HEIGHT)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.cam.exponent" valueReference="43" description="Exponent c_e of the cams' super-ellipse, greater than 1 (MF-Swift ELLIPS_ORDER)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="tire.cam.spacingRatio" valueReference="44" description="Distance l_s between the two cams over the static contact length of one tyre (MF-Swift ELLIPS_SHIFT)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="road.roughness" valueReference="22" description="Displacement PSD Gd(n0) at n0 = 0.1 cycle/m, used when road.class = Custom" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0.000256"/>
    </ScalarVariable>
    <ScalarVariable name="road.waviness" valueReference="23" description="Waviness w in Gd(n) = Gd(n0) (n/n0)^-w" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" max="10" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.minFrequency" valueReference="24" description="Lower end of the generated band (spatial frequency)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0.0001" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="road.maxFrequency" valueReference="25" description="Upper end of the generated band (spatial frequency)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" max="100" start="2.83"/>
    </ScalarVariable>
    <ScalarVariable name="road.cutoffFrequency" valueReference="26" description="Cut-off n_c of the Wiener generator; 0 = pure (drifting) Wiener process" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="0" max="100" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="solver.internalStep" valueReference="27" description="Internal step (upper bound); the grid is fixed in time, t = t0 + n h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" max="0.1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.startTime" valueReference="28" description="ISO 2631-1 figures ignore what comes before this time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.bumpTravel" valueReference="29" description="Free compression travel of the front suspension from static to the bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.bumpTravel" valueReference="30" description="Free compression travel of the rear suspension from static to the bump stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.reboundTravel" valueReference="31" description="Free extension travel of the front suspension from static to the rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.reboundTravel" valueReference="32" description="Free extension travel of the rear suspension from static to the rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.reboundRatio" valueReference="34" description="Rebound / compression damping rate of the front damper below the knee (documentation: model/dampers.md#damper-curve)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.reboundRatio" valueReference="35" description="Rebound / compression damping rate of the rear damper below the knee (documentation: model/dampers.md#damper-curve)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.kneeVelocity" valueReference="36" description="Knee of the front damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.kneeVelocity" valueReference="37" description="Knee of the rear damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.highSpeedRatio" valueReference="38" description="Slope of the front damper curve above the knee / slope below it (below 1: digressive)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.highSpeedRatio" valueReference="39" description="Slope of the rear damper curve above the knee / slope below it (below 1: digressive)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stopStiffness" valueReference="33" description="Stop spring rate (whole axle), bump and rebound, acting on the travel beyond the stop" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="tire.unilateralContact" valueReference="2" description="The tyre pushes but cannot pull: off the road the wheel flies; false: the linear tyre, which also pulls (documentation: model/vehicle.md#equations-of-motion)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stops" valueReference="3" description="Bump and rebound stops act beyond the free travel; false: no stops (the linear model)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="engine.order" valueReference="1" description="Excitation order of the crank speed (2: an inline-4's second-order shaking force)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.class" valueReference="2" description="ISO 8608 road class (sets Gd(n0)); Custom uses road.roughness" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road.generator" valueReference="3" description="How the road profile is made (documentation: model/road.md#generators)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadGenerator" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping" valueReference="14" description="How the tyre sees the road: PointContact, the height under the wheel; TandemCam, the mean height of two cams resting on it (documentation: model/tyre.md#the-model)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TireEnveloping" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.classCode" valueReference="11" description="road.class as an Integer, for importers without Enumerations: 1 (A) to 8 (H), 9 (Custom); either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="9" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road.generatorCode" valueReference="12" description="road.generator as an Integer, for importers without Enumerations: 1 Spectral, 2 Harmonic, 3 Wiener, 4 External, 5 OpenCRG; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.envelopingCode" valueReference="15" description="tire.enveloping as an Integer, for importers without Enumerations: 1 PointContact, 2 TandemCam; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="4" description="Seed of the road generator: the same seed gives the same road at any speed, on every platform" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.crg.file" valueReference="300" description="OpenCRG file: an absolute path, a file: URI or a name in the FMU's resources folder; &quot;&quot; = the shipped Belgian block (opencrg/belgian_block.crg)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="road.crg.v" valueReference="300" description="Lateral position of the wheel track on the OpenCRG surface, left +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.crg.uStart" valueReference="301" description="u of the front wheel at distance 0 on the OpenCRG surface; the start value -1e30 = the data set's first u (730 m for the shipped Belgian block), as read back after initialisation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1e30"/>
    </ScalarVariable>
    <ScalarVariable name="road.crg.borderMode" valueReference="300" description="Beyond the OpenCRG data in u: Keep (the last value), Repeat (end to end), Reflect, Zero" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="CrgBorderMode" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.crg.borderModeCode" valueReference="301" description="road.crg.borderMode as an Integer, for importers without Enumerations: 1 Keep, 2 Repeat, 3 Reflect, 4 Zero; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.stiffness" valueReference="50" description="Vertical stiffness of one tyre from the pressure law" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.frontAxleLoadShare" valueReference="51" description="Static front-axle share of the vehicle weight" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.effectiveRoughness" valueReference="52" description="Gd(n0) in force (from road.class, or road.roughness for Custom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="tire.radius" valueReference="53" description="Unloaded tyre radius r0 = rimDiameter/2 + aspectRatio width" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.contactLength" valueReference="54" description="Static contact length 2a of one front tyre at half the axle's static load and the set pressure (documentation: model/tyre.md#parameters-and-their-sources)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.contactLength" valueReference="55" description="Static contact length 2a of one rear tyre at half the axle's static load and the set pressure" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="60" description="Forward speed; may change during the run; 0 to 150 m/s" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="0" max="150" start="16.666666666666668"/>
    </ScalarVariable>
    <ScalarVariable name="road.heightInput" valueReference="61" description="Front-wheel road height when road.generator = External; the rear wheel replays it one wheelbase later" causality="input" variability="continuous">
      <Real unit="m" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.heave" valueReference="100" description="Body heave at the CG, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.heaveVelocity" valueReference="101" description="Body heave velocity at the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.heaveAcceleration" valueReference="102" description="Body vertical acceleration at the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="103" description="Body pitch, nose up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchRate" valueReference="104" description="Body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchAcceleration" valueReference="105" description="Body pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.acceleration" valueReference="106" description="Vertical acceleration at the driver-seat base" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="engine.heave" valueReference="107" description="Engine heave, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="engine.acceleration" valueReference="108" description="Engine vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="engine.force" valueReference="109" description="Engine shaking force P(t) = U w^2 cos(w t)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="engine.mountTravel" valueReference="110" description="Engine mount travel, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.heave" valueReference="111" description="Front axle heave, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.acceleration" valueReference="112" description="Front axle vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.heave" valueReference="113" description="Rear axle heave, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.acceleration" valueReference="114" description="Rear axle vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.travel" valueReference="115" description="Front suspension travel, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.travel" valueReference="116" description="Rear suspension travel, compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.load" valueReference="117" description="Dynamic front tyre load (whole axle), compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.load" valueReference="118" description="Dynamic rear tyre load (whole axle), compression positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.airborneTime" valueReference="122" description="Total time the front tyre has spent off the road since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.airborneTime" valueReference="123" description="Total time the rear tyre has spent off the road since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.stopForce" valueReference="124" description="Force of the front bump (+) or rebound (-) stop" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.stopForce" valueReference="125" description="Force of the rear bump (+) or rebound (-) stop" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.damperForce" valueReference="126" description="Force of the front damper, compression positive (its curve at the travel's rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.damperForce" valueReference="127" description="Force of the rear damper, compression positive (its curve at the travel's rate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.height" valueReference="119" description="Road height under the front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.height" valueReference="120" description="Road height under the rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.front.effectiveHeight" valueReference="138" description="Height the front tyre sees: the tandem cams' mean height with tire.enveloping = TandemCam, the road height with PointContact or the External road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road.rear.effectiveHeight" valueReference="139" description="Height the rear tyre sees (as road.front.effectiveHeight, one wheelbase behind)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.distance" valueReference="121" description="Distance travelled by the front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.weightedAcceleration" valueReference="130" description="Wk-weighted vertical seat acceleration (ISO 2631-1, filter integrated exactly with the vehicle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.runningRms" valueReference="131" description="Running RMS of the weighted seat acceleration, linear integration over tau = 1 s (ISO 2631-1 eq. 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.aw" valueReference="132" description="Frequency-weighted RMS seat acceleration a_w since comfort.startTime (ISO 2631-1 6.4.2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.mtvv" valueReference="133" description="Maximum transient vibration value: largest running RMS so far (ISO 2631-1 6.3.1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.vdv" valueReference="134" description="Vibration dose value (integral of a_w^4)^(1/4), in m/s^1.75 (ISO 2631-1 6.3.2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="comfort.seat.crestFactor" valueReference="135" description="Peak / a_w of the weighted seat acceleration (basic method valid up to 9, ISO 2631-1 6.2.1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.pitch.aw" valueReference="136" description="We-weighted RMS pitch acceleration since comfort.startTime" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.overall" valueReference="137" description="Vibration total value a_v = sqrt(a_wz^2 + (0.4 m/rad a_w,pitch)^2) for comfort, seat (ISO 2631-1 8.2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.reaction" valueReference="5" description="Likely comfort reaction to comfort.overall (ISO 2631-1 Annex C; overlapping bands split at their geometric means)" causality="output" variability="discrete" initial="calculated">
      <Enumeration declaredType="ComfortReaction"/>
    </ScalarVariable>
    <ScalarVariable name="comfort.reactionCode" valueReference="13" description="comfort.reaction as an Integer, for importers without Enumerations: 1 not uncomfortable … 6 extremely uncomfortable" causality="output" variability="discrete" initial="calculated">
      <Integer min="1" max="6"/>
    </ScalarVariable>
    <ScalarVariable name="tire.liftOff" valueReference="1" description="A tyre has left the road at some time during the run (with tire.unilateralContact = false: its dynamic load has reached minus its static load, where the linear tyre would pull)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.front.inContact" valueReference="4" description="The front tyre touches the road now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.rear.inContact" valueReference="5" description="The rear tyre touches the road now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tire.liftOffCount" valueReference="6" description="Lift-offs of either tyre since the start" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stopContactCount" valueReference="7" description="Bump or rebound stop engagements of either axle since the start" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damperSwitchCount" valueReference="8" description="Moves of either damper onto another piece of its curve since the start" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stats.seat.acceleration.rms" valueReference="200" description="RMS of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.seat.acceleration.min" valueReference="201" description="Least value of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.seat.acceleration.max" valueReference="202" description="Greatest value of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.heaveAcceleration.rms" valueReference="203" description="RMS of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.heaveAcceleration.min" valueReference="204" description="Least value of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.heaveAcceleration.max" valueReference="205" description="Greatest value of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.pitchAcceleration.rms" valueReference="206" description="RMS of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.pitchAcceleration.min" valueReference="207" description="Least value of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.body.pitchAcceleration.max" valueReference="208" description="Greatest value of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.engine.acceleration.rms" valueReference="209" description="RMS of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.engine.acceleration.min" valueReference="210" description="Least value of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.engine.acceleration.max" valueReference="211" description="Greatest value of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.front.acceleration.rms" valueReference="212" description="RMS of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.front.acceleration.min" valueReference="213" description="Least value of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.front.acceleration.max" valueReference="214" description="Greatest value of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.rear.acceleration.rms" valueReference="215" description="RMS of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.rear.acceleration.min" valueReference="216" description="Least value of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.axle.rear.acceleration.max" valueReference="217" description="Greatest value of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.travel.rms" valueReference="218" description="RMS of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.travel.min" valueReference="219" description="Least value of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.travel.max" valueReference="220" description="Greatest value of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.travel.rms" valueReference="221" description="RMS of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.travel.min" valueReference="222" description="Least value of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.travel.max" valueReference="223" description="Greatest value of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.front.load.rms" valueReference="224" description="RMS of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.front.load.min" valueReference="225" description="Least value of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.front.load.max" valueReference="226" description="Greatest value of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.rear.load.rms" valueReference="227" description="RMS of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.rear.load.min" valueReference="228" description="Least value of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.tire.rear.load.max" valueReference="229" description="Greatest value of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.damperForce.rms" valueReference="230" description="RMS of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.damperForce.min" valueReference="231" description="Least value of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.damperForce.max" valueReference="232" description="Greatest value of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.damperForce.rms" valueReference="233" description="RMS of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.damperForce.min" valueReference="234" description="Least value of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.damperForce.max" valueReference="235" description="Greatest value of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.stopForce.rms" valueReference="236" description="RMS of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.stopForce.min" valueReference="237" description="Least value of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.front.stopForce.max" valueReference="238" description="Greatest value of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.stopForce.rms" valueReference="239" description="RMS of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.stopForce.min" valueReference="240" description="Least value of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stats.suspension.rear.stopForce.max" valueReference="241" description="Greatest value of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="68" dependencies=""/>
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
      <Unknown index="80" dependencies="67"/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies="67"/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies="67"/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies="67"/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="60" dependencies="18 19 20"/>
      <Unknown index="61" dependencies="1 3 4 5 6 7 8"/>
      <Unknown index="62" dependencies="27 48"/>
      <Unknown index="63" dependencies="19 20 22"/>
      <Unknown index="64" dependencies="1 3 4 5 6 7 8 18 19 20 22"/>
      <Unknown index="65" dependencies="1 3 4 5 6 7 8 18 19 20 22"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
