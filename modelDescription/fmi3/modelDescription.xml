<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VehicleRide" instantiationToken="{5f151363-337d-5bf9-9890-63738c679f5b}" description="5-DOF half vehicle (body bounce and pitch, engine on mounts, front and rear axles) on an ISO 8608 random road with engine excitation" author="VehicleRide developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="vehicle-ride 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="VehicleRide" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true"/>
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
    <EnumerationType name="RoadClass" description="ISO 8608 road class">
      <Item name="A" value="1" description="Gd(n0) = 16e-6 m3"/>
      <Item name="B" value="2" description="Gd(n0) = 64e-6 m3"/>
      <Item name="C" value="3" description="Gd(n0) = 256e-6 m3"/>
      <Item name="D" value="4" description="Gd(n0) = 1024e-6 m3"/>
      <Item name="E" value="5" description="Gd(n0) = 4096e-6 m3"/>
      <Item name="F" value="6" description="Gd(n0) = 16384e-6 m3"/>
      <Item name="G" value="7" description="Gd(n0) = 65536e-6 m3"/>
      <Item name="H" value="8" description="Gd(n0) = 262144e-6 m3"/>
      <Item name="Custom" value="9" description="Gd(n0) = road.roughness"/>
    </EnumerationType>
    <EnumerationType name="ComfortReaction" description="ISO 2631-1 Annex C comfort reactions">
      <Item name="NotUncomfortable" value="1" description="below 0.315 m/s2"/>
      <Item name="ALittleUncomfortable" value="2" description="0.315 to 0.63 m/s2 (here up to 0.561)"/>
      <Item name="FairlyUncomfortable" value="3" description="0.5 to 1 m/s2 (here 0.561 to 0.894)"/>
      <Item name="Uncomfortable" value="4" description="0.8 to 1.6 m/s2 (here 0.894 to 1.414)"/>
      <Item name="VeryUncomfortable" value="5" description="1.25 to 2.5 m/s2 (here 1.414 to 2.236)"/>
      <Item name="ExtremelyUncomfortable" value="6" description="above 2 m/s2 (here from 2.236)"/>
    </EnumerationType>
    <EnumerationType name="RoadGenerator" description="Road profile generator">
      <Item name="Spectral" value="1" description="Random-phase cosine sum (inverse FFT) on the band"/>
      <Item name="Harmonic" value="2" description="One sine per 1/3-octave band (third source paper)"/>
      <Item name="Wiener" value="3" description="Wiener process, optionally with a cut-off (first source paper)"/>
      <Item name="External" value="4" description="Front height from road.heightInput; rear replays it one wheelbase later"/>
      <Item name="OpenCRG" value="5" description="A wheel track of an ASAM OpenCRG surface (road.crg.*); rear a wheelbase behind"/>
    </EnumerationType>
    <EnumerationType name="TireEnveloping" description="How the tyre sees the road">
      <Item name="PointContact" value="1" description="The road height under the wheel centre"/>
      <Item name="TandemCam" value="2" description="The mean height of two super-elliptical cams resting on the road (Schmeitz 2004)"/>
    </EnumerationType>
    <EnumerationType name="CrgBorderMode" description="OpenCRG surface beyond its data in u">
      <Item name="Keep" value="1" description="The height at the nearest end"/>
      <Item name="Repeat" value="2" description="The data repeated end to end"/>
      <Item name="Reflect" value="3" description="The data mirrored at its ends"/>
      <Item name="Zero" value="4" description="Height 0"/>
    </EnumerationType>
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
    <Float64 name="time" valueReference="50000" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="body.mass" valueReference="1" description="Sprung mass without the engine" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1013"/>
    <Float64 name="body.pitchInertia" valueReference="2" description="Body pitch inertia about its CG" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1670"/>
    <Float64 name="engine.mass" valueReference="3" description="Engine (powertrain) mass on its mounts" causality="parameter" variability="fixed" initial="exact" unit="kg" start="160"/>
    <Float64 name="axle.front.mass" valueReference="4" description="Front unsprung mass (whole axle)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="85"/>
    <Float64 name="axle.rear.mass" valueReference="5" description="Rear unsprung mass (whole axle)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="75"/>
    <Float64 name="geometry.frontAxle" valueReference="6" description="Body CG to front axle, ahead (positive)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.19"/>
    <Float64 name="geometry.rearAxle" valueReference="7" description="Body CG to rear axle, behind (positive)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.41"/>
    <Float64 name="geometry.engineMount" valueReference="8" description="Body CG to the engine-mount resultant, ahead positive" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.29"/>
    <Float64 name="geometry.seat" valueReference="9" description="Body CG to the driver-seat base, ahead positive" causality="parameter" variability="fixed" initial="exact" unit="m" start="-0.15"/>
    <Float64 name="suspension.front.stiffness" valueReference="10" description="Front suspension wheel rate (whole axle)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="45000"/>
    <Float64 name="suspension.rear.stiffness" valueReference="11" description="Rear suspension wheel rate (whole axle)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="36000"/>
    <Float64 name="suspension.front.damping" valueReference="12" description="Front damping (whole axle)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" start="3400"/>
    <Float64 name="suspension.rear.damping" valueReference="13" description="Rear damping (whole axle)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" start="2500"/>
    <Float64 name="engine.mountStiffness" valueReference="14" description="Engine mount stiffness (all mounts)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="510000"/>
    <Float64 name="engine.mountDamping" valueReference="15" description="Engine mount damping (all mounts)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" start="1500"/>
    <Float64 name="engine.speed" valueReference="16" description="Crank speed" causality="parameter" variability="tunable" initial="exact" unit="rpm" min="0" start="750"/>
    <Float64 name="engine.unbalance" valueReference="17" description="Unbalance U in P = U w^2 cos(w t), w = 2 pi order speed/60; 0 switches the engine excitation off" causality="parameter" variability="tunable" initial="exact" unit="kg.m" min="0" start="0.00645"/>
    <Float64 name="tire.pressure" valueReference="18" description="Inflation pressure; sets the tyre stiffness by Rhyne's law k[kgf/mm] = 0.00028 p[kPa] sqrt(W[mm] D[mm]) + 3.45" causality="parameter" variability="tunable" initial="exact" unit="Pa" displayUnit="MPa" start="250000"/>
    <Float64 name="tire.width" valueReference="19" description="Tyre section width, for the stiffness law" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.195"/>
    <Float64 name="tire.rimDiameter" valueReference="20" description="Rim diameter, for the stiffness law" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.381"/>
    <Float64 name="tire.damping" valueReference="21" description="Tyre damping per axle (0 by default: with a white road velocity it makes axle accelerations unbounded)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" start="0"/>
    <Float64 name="tire.aspectRatio" valueReference="40" description="Sidewall height / section width (65 for a 195/65R15): unloaded radius r0 = rimDiameter/2 + aspectRatio width" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.65"/>
    <Float64 name="tire.cam.lengthRatio" valueReference="41" description="Half-length a_e of each enveloping cam over r0 (MF-Swift ELLIPS_LENGTH; documentation: model/tyre.md#parameters-and-their-sources)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tire.cam.heightRatio" valueReference="42" description="Half-height b_e of each enveloping cam over r0 (MF-Swift ELLIPS_HEIGHT)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1"/>
    <Float64 name="tire.cam.exponent" valueReference="43" description="Exponent c_e of the cams' super-ellipse, greater than 1 (MF-Swift ELLIPS_ORDER)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.8"/>
    <Float64 name="tire.cam.spacingRatio" valueReference="44" description="Distance l_s between the two cams over the static contact length of one tyre (MF-Swift ELLIPS_SHIFT)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.8"/>
    <Float64 name="road.roughness" valueReference="22" description="Displacement PSD Gd(n0) at n0 = 0.1 cycle/m, used when road.class = Custom" causality="parameter" variability="fixed" initial="exact" unit="m3" start="0.000256"/>
    <Float64 name="road.waviness" valueReference="23" description="Waviness w in Gd(n) = Gd(n0) (n/n0)^-w" causality="parameter" variability="fixed" initial="exact" unit="1" max="10" start="2"/>
    <Float64 name="road.minFrequency" valueReference="24" description="Lower end of the generated band (spatial frequency)" causality="parameter" variability="fixed" initial="exact" unit="1/m" min="0.0001" start="0.011"/>
    <Float64 name="road.maxFrequency" valueReference="25" description="Upper end of the generated band (spatial frequency)" causality="parameter" variability="fixed" initial="exact" unit="1/m" max="100" start="2.83"/>
    <Float64 name="road.cutoffFrequency" valueReference="26" description="Cut-off n_c of the Wiener generator; 0 = pure (drifting) Wiener process" causality="parameter" variability="fixed" initial="exact" unit="1/m" min="0" max="100" start="0.011"/>
    <Float64 name="solver.internalStep" valueReference="27" description="Internal step (upper bound); the grid is fixed in time, t = t0 + n h" causality="parameter" variability="fixed" initial="exact" unit="s" max="0.1" start="0.001"/>
    <Float64 name="comfort.startTime" valueReference="28" description="ISO 2631-1 figures ignore what comes before this time" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
    <Float64 name="suspension.front.bumpTravel" valueReference="29" description="Free compression travel of the front suspension from static to the bump stop" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.08"/>
    <Float64 name="suspension.rear.bumpTravel" valueReference="30" description="Free compression travel of the rear suspension from static to the bump stop" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.08"/>
    <Float64 name="suspension.front.reboundTravel" valueReference="31" description="Free extension travel of the front suspension from static to the rebound stop" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1"/>
    <Float64 name="suspension.rear.reboundTravel" valueReference="32" description="Free extension travel of the rear suspension from static to the rebound stop" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1"/>
    <Float64 name="suspension.front.reboundRatio" valueReference="34" description="Rebound / compression damping rate of the front damper below the knee (documentation: model/dampers.md#damper-curve)" causality="parameter" variability="tunable" initial="exact" unit="1" start="1"/>
    <Float64 name="suspension.rear.reboundRatio" valueReference="35" description="Rebound / compression damping rate of the rear damper below the knee (documentation: model/dampers.md#damper-curve)" causality="parameter" variability="tunable" initial="exact" unit="1" start="1"/>
    <Float64 name="suspension.front.kneeVelocity" valueReference="36" description="Knee of the front damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity" causality="parameter" variability="tunable" initial="exact" unit="m/s" start="0.1"/>
    <Float64 name="suspension.rear.kneeVelocity" valueReference="37" description="Knee of the rear damper curve: the slopes change by highSpeedRatio beyond +-kneeVelocity" causality="parameter" variability="tunable" initial="exact" unit="m/s" start="0.1"/>
    <Float64 name="suspension.front.highSpeedRatio" valueReference="38" description="Slope of the front damper curve above the knee / slope below it (below 1: digressive)" causality="parameter" variability="tunable" initial="exact" unit="1" min="0" start="1"/>
    <Float64 name="suspension.rear.highSpeedRatio" valueReference="39" description="Slope of the rear damper curve above the knee / slope below it (below 1: digressive)" causality="parameter" variability="tunable" initial="exact" unit="1" min="0" start="1"/>
    <Float64 name="suspension.stopStiffness" valueReference="33" description="Stop spring rate (whole axle), bump and rebound, acting on the travel beyond the stop" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="250000"/>
    <Boolean name="tire.unilateralContact" valueReference="20002" description="The tyre pushes but cannot pull: off the road the wheel flies; false: the linear tyre, which also pulls (documentation: model/vehicle.md#equations-of-motion)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="suspension.stops" valueReference="20003" description="Bump and rebound stops act beyond the free travel; false: no stops (the linear model)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="engine.order" valueReference="10001" description="Excitation order of the crank speed (2: an inline-4's second-order shaking force)" causality="parameter" variability="fixed" initial="exact" min="1" max="16" start="2"/>
    <Enumeration name="road.class" valueReference="10002" description="ISO 8608 road class (sets Gd(n0)); Custom uses road.roughness" causality="parameter" variability="fixed" initial="exact" declaredType="RoadClass" start="3"/>
    <Enumeration name="road.generator" valueReference="10003" description="How the road profile is made (documentation: model/road.md#generators)" causality="parameter" variability="fixed" initial="exact" declaredType="RoadGenerator" start="1"/>
    <Enumeration name="tire.enveloping" valueReference="10014" description="How the tyre sees the road: PointContact, the height under the wheel; TandemCam, the mean height of two cams resting on it (documentation: model/tyre.md#the-model)" causality="parameter" variability="fixed" initial="exact" declaredType="TireEnveloping" start="2"/>
    <Int32 name="road.classCode" valueReference="10011" description="road.class as an Integer, for importers without Enumerations: 1 (A) to 8 (H), 9 (Custom); either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact" min="1" max="9" start="3"/>
    <Int32 name="road.generatorCode" valueReference="10012" description="road.generator as an Integer, for importers without Enumerations: 1 Spectral, 2 Harmonic, 3 Wiener, 4 External, 5 OpenCRG; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact" min="1" max="5" start="1"/>
    <Int32 name="tire.envelopingCode" valueReference="10015" description="tire.enveloping as an Integer, for importers without Enumerations: 1 PointContact, 2 TandemCam; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="2"/>
    <Int32 name="road.seed" valueReference="10004" description="Seed of the road generator: the same seed gives the same road at any speed, on every platform" causality="parameter" variability="fixed" initial="exact" min="0" start="1"/>
    <String name="road.crg.file" valueReference="30300" description="OpenCRG file: an absolute path, a file: URI or a name in the FMU's resources folder; &quot;&quot; = the shipped Belgian block (opencrg/belgian_block.crg)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Binary name="road.crg.data" valueReference="40300" description="FMI 3.0 only: the bytes of an OpenCRG file, for an importer that runs the FMU where the file is not; when not empty they are read instead of road.crg.file" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </Binary>
    <Float64 name="road.crg.v" valueReference="300" description="Lateral position of the wheel track on the OpenCRG surface, left +" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="road.crg.uStart" valueReference="301" description="u of the front wheel at distance 0 on the OpenCRG surface; the start value -1e30 = the data set's first u (730 m for the shipped Belgian block), as read back after initialisation" causality="parameter" variability="fixed" initial="exact" unit="m" start="-1e30"/>
    <Enumeration name="road.crg.borderMode" valueReference="10300" description="Beyond the OpenCRG data in u: Keep (the last value), Repeat (end to end), Reflect, Zero" causality="parameter" variability="fixed" initial="exact" declaredType="CrgBorderMode" start="1"/>
    <Int32 name="road.crg.borderModeCode" valueReference="10301" description="road.crg.borderMode as an Integer, for importers without Enumerations: 1 Keep, 2 Repeat, 3 Reflect, 4 Zero; either of the pair set to its start value leaves a value the other chose before" causality="parameter" variability="fixed" initial="exact" min="1" max="4" start="1"/>
    <Float64 name="tire.stiffness" valueReference="50" description="Vertical stiffness of one tyre from the pressure law" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N/m"/>
    <Float64 name="vehicle.frontAxleLoadShare" valueReference="51" description="Static front-axle share of the vehicle weight" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1"/>
    <Float64 name="road.effectiveRoughness" valueReference="52" description="Gd(n0) in force (from road.class, or road.roughness for Custom)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m3"/>
    <Float64 name="tire.radius" valueReference="53" description="Unloaded tyre radius r0 = rimDiameter/2 + aspectRatio width" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="tire.front.contactLength" valueReference="54" description="Static contact length 2a of one front tyre at half the axle's static load and the set pressure (documentation: model/tyre.md#parameters-and-their-sources)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="tire.rear.contactLength" valueReference="55" description="Static contact length 2a of one rear tyre at half the axle's static load and the set pressure" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="vehicle.speed" valueReference="60" description="Forward speed; may change during the run; 0 to 150 m/s" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" displayUnit="km/h" min="0" max="150" start="16.666666666666668"/>
    <Float64 name="road.heightInput" valueReference="61" description="Front-wheel road height when road.generator = External; the rear wheel replays it one wheelbase later" causality="input" variability="continuous" intermediateUpdate="true" unit="m" min="-10" max="10" start="0"/>
    <Float64 name="body.heave" valueReference="100" description="Body heave at the CG, up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="body.heaveVelocity" valueReference="101" description="Body heave velocity at the CG" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s"/>
    <Float64 name="body.heaveAcceleration" valueReference="102" description="Body vertical acceleration at the CG" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="body.pitch" valueReference="103" description="Body pitch, nose up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad"/>
    <Float64 name="body.pitchRate" valueReference="104" description="Body pitch rate" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="body.pitchAcceleration" valueReference="105" description="Body pitch acceleration" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="seat.acceleration" valueReference="106" description="Vertical acceleration at the driver-seat base" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="engine.heave" valueReference="107" description="Engine heave, up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="engine.acceleration" valueReference="108" description="Engine vertical acceleration" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="engine.force" valueReference="109" description="Engine shaking force P(t) = U w^2 cos(w t)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="engine.mountTravel" valueReference="110" description="Engine mount travel, compression positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="axle.front.heave" valueReference="111" description="Front axle heave, up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="axle.front.acceleration" valueReference="112" description="Front axle vertical acceleration" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="axle.rear.heave" valueReference="113" description="Rear axle heave, up positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="axle.rear.acceleration" valueReference="114" description="Rear axle vertical acceleration" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="suspension.front.travel" valueReference="115" description="Front suspension travel, compression positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="suspension.rear.travel" valueReference="116" description="Rear suspension travel, compression positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="tire.front.load" valueReference="117" description="Dynamic front tyre load (whole axle), compression positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="tire.rear.load" valueReference="118" description="Dynamic rear tyre load (whole axle), compression positive" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="tire.front.airborneTime" valueReference="122" description="Total time the front tyre has spent off the road since the start" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="s"/>
    <Float64 name="tire.rear.airborneTime" valueReference="123" description="Total time the rear tyre has spent off the road since the start" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="s"/>
    <Float64 name="suspension.front.stopForce" valueReference="124" description="Force of the front bump (+) or rebound (-) stop" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="suspension.rear.stopForce" valueReference="125" description="Force of the rear bump (+) or rebound (-) stop" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="suspension.front.damperForce" valueReference="126" description="Force of the front damper, compression positive (its curve at the travel's rate)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="suspension.rear.damperForce" valueReference="127" description="Force of the rear damper, compression positive (its curve at the travel's rate)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="road.front.height" valueReference="119" description="Road height under the front wheel" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="road.rear.height" valueReference="120" description="Road height under the rear wheel" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="road.front.effectiveHeight" valueReference="138" description="Height the front tyre sees: the tandem cams' mean height with tire.enveloping = TandemCam, the road height with PointContact or the External road" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="road.rear.effectiveHeight" valueReference="139" description="Height the rear tyre sees (as road.front.effectiveHeight, one wheelbase behind)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="vehicle.distance" valueReference="121" description="Distance travelled by the front wheel" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="comfort.seat.weightedAcceleration" valueReference="130" description="Wk-weighted vertical seat acceleration (ISO 2631-1, filter integrated exactly with the vehicle)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="comfort.seat.runningRms" valueReference="131" description="Running RMS of the weighted seat acceleration, linear integration over tau = 1 s (ISO 2631-1 eq. 2)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="comfort.seat.aw" valueReference="132" description="Frequency-weighted RMS seat acceleration a_w since comfort.startTime (ISO 2631-1 6.4.2)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="comfort.seat.mtvv" valueReference="133" description="Maximum transient vibration value: largest running RMS so far (ISO 2631-1 6.3.1)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="comfort.seat.vdv" valueReference="134" description="Vibration dose value (integral of a_w^4)^(1/4), in m/s^1.75 (ISO 2631-1 6.3.2)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true"/>
    <Float64 name="comfort.seat.crestFactor" valueReference="135" description="Peak / a_w of the weighted seat acceleration (basic method valid up to 9, ISO 2631-1 6.2.1)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="1"/>
    <Float64 name="comfort.pitch.aw" valueReference="136" description="We-weighted RMS pitch acceleration since comfort.startTime" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="comfort.overall" valueReference="137" description="Vibration total value a_v = sqrt(a_wz^2 + (0.4 m/rad a_w,pitch)^2) for comfort, seat (ISO 2631-1 8.2)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Enumeration name="comfort.reaction" valueReference="10005" description="Likely comfort reaction to comfort.overall (ISO 2631-1 Annex C; overlapping bands split at their geometric means)" causality="output" variability="discrete" initial="calculated" declaredType="ComfortReaction"/>
    <Int32 name="comfort.reactionCode" valueReference="10013" description="comfort.reaction as an Integer, for importers without Enumerations: 1 not uncomfortable … 6 extremely uncomfortable" causality="output" variability="discrete" initial="calculated" min="1" max="6"/>
    <Boolean name="tire.liftOff" valueReference="20001" description="A tyre has left the road at some time during the run (with tire.unilateralContact = false: its dynamic load has reached minus its static load, where the linear tyre would pull)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="tire.front.inContact" valueReference="20004" description="The front tyre touches the road now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="tire.rear.inContact" valueReference="20005" description="The rear tyre touches the road now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="tire.liftOffCount" valueReference="10006" description="Lift-offs of either tyre since the start" causality="output" variability="discrete" initial="calculated" min="0"/>
    <Int32 name="suspension.stopContactCount" valueReference="10007" description="Bump or rebound stop engagements of either axle since the start" causality="output" variability="discrete" initial="calculated" min="0"/>
    <Int32 name="suspension.damperSwitchCount" valueReference="10008" description="Moves of either damper onto another piece of its curve since the start" causality="output" variability="discrete" initial="calculated" min="0"/>
    <Float64 name="stats.seat.acceleration.rms" valueReference="200" description="RMS of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.seat.acceleration.min" valueReference="201" description="Least value of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.seat.acceleration.max" valueReference="202" description="Greatest value of seat.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.body.heaveAcceleration.rms" valueReference="203" description="RMS of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.body.heaveAcceleration.min" valueReference="204" description="Least value of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.body.heaveAcceleration.max" valueReference="205" description="Greatest value of body.heaveAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.body.pitchAcceleration.rms" valueReference="206" description="RMS of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="stats.body.pitchAcceleration.min" valueReference="207" description="Least value of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="stats.body.pitchAcceleration.max" valueReference="208" description="Greatest value of body.pitchAcceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="stats.engine.acceleration.rms" valueReference="209" description="RMS of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.engine.acceleration.min" valueReference="210" description="Least value of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.engine.acceleration.max" valueReference="211" description="Greatest value of engine.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.front.acceleration.rms" valueReference="212" description="RMS of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.front.acceleration.min" valueReference="213" description="Least value of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.front.acceleration.max" valueReference="214" description="Greatest value of axle.front.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.rear.acceleration.rms" valueReference="215" description="RMS of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.rear.acceleration.min" valueReference="216" description="Least value of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.axle.rear.acceleration.max" valueReference="217" description="Greatest value of axle.rear.acceleration over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m/s2"/>
    <Float64 name="stats.suspension.front.travel.rms" valueReference="218" description="RMS of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.suspension.front.travel.min" valueReference="219" description="Least value of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.suspension.front.travel.max" valueReference="220" description="Greatest value of suspension.front.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.suspension.rear.travel.rms" valueReference="221" description="RMS of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.suspension.rear.travel.min" valueReference="222" description="Least value of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.suspension.rear.travel.max" valueReference="223" description="Greatest value of suspension.rear.travel over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="m"/>
    <Float64 name="stats.tire.front.load.rms" valueReference="224" description="RMS of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.tire.front.load.min" valueReference="225" description="Least value of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.tire.front.load.max" valueReference="226" description="Greatest value of tire.front.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.tire.rear.load.rms" valueReference="227" description="RMS of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.tire.rear.load.min" valueReference="228" description="Least value of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.tire.rear.load.max" valueReference="229" description="Greatest value of tire.rear.load over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.damperForce.rms" valueReference="230" description="RMS of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.damperForce.min" valueReference="231" description="Least value of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.damperForce.max" valueReference="232" description="Greatest value of suspension.front.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.damperForce.rms" valueReference="233" description="RMS of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.damperForce.min" valueReference="234" description="Least value of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.damperForce.max" valueReference="235" description="Greatest value of suspension.rear.damperForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.stopForce.rms" valueReference="236" description="RMS of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.stopForce.min" valueReference="237" description="Least value of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.front.stopForce.max" valueReference="238" description="Greatest value of suspension.front.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.stopForce.rms" valueReference="239" description="RMS of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.stopForce.min" valueReference="240" description="Least value of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
    <Float64 name="stats.suspension.rear.stopForce.max" valueReference="241" description="Greatest value of suspension.rear.stopForce over the comfort window (every internal grid point from comfort.startTime on)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" unit="N"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies="61"/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies="61"/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="119" dependencies="61"/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="138" dependencies="61"/>
    <Output valueReference="139" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="137" dependencies=""/>
    <Output valueReference="10005" dependencies=""/>
    <Output valueReference="10013" dependencies=""/>
    <Output valueReference="20001" dependencies=""/>
    <Output valueReference="20004" dependencies=""/>
    <Output valueReference="20005" dependencies=""/>
    <Output valueReference="10006" dependencies=""/>
    <Output valueReference="10007" dependencies=""/>
    <Output valueReference="10008" dependencies=""/>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="203" dependencies=""/>
    <Output valueReference="204" dependencies=""/>
    <Output valueReference="205" dependencies=""/>
    <Output valueReference="206" dependencies=""/>
    <Output valueReference="207" dependencies=""/>
    <Output valueReference="208" dependencies=""/>
    <Output valueReference="209" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="230" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <Output valueReference="232" dependencies=""/>
    <Output valueReference="233" dependencies=""/>
    <Output valueReference="234" dependencies=""/>
    <Output valueReference="235" dependencies=""/>
    <Output valueReference="236" dependencies=""/>
    <Output valueReference="237" dependencies=""/>
    <Output valueReference="238" dependencies=""/>
    <Output valueReference="239" dependencies=""/>
    <Output valueReference="240" dependencies=""/>
    <Output valueReference="241" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies="18 19 20"/>
    <InitialUnknown valueReference="51" dependencies="1 3 4 5 6 7 8"/>
    <InitialUnknown valueReference="52" dependencies="22 10002"/>
    <InitialUnknown valueReference="53" dependencies="19 20 40"/>
    <InitialUnknown valueReference="54" dependencies="1 3 4 5 6 7 8 18 19 20 40"/>
    <InitialUnknown valueReference="55" dependencies="1 3 4 5 6 7 8 18 19 20 40"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="10005"/>
    <InitialUnknown valueReference="10013"/>
    <InitialUnknown valueReference="20001"/>
    <InitialUnknown valueReference="20004"/>
    <InitialUnknown valueReference="20005"/>
    <InitialUnknown valueReference="10006"/>
    <InitialUnknown valueReference="10007"/>
    <InitialUnknown valueReference="10008"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
  </ModelStructure>
</fmiModelDescription>
