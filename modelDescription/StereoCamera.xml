<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="StereoCamera"
  guid="{ac528e66-4b93-897e-aaf1-036f45623008}"
  description="Stereo pinhole camera on the chaser observing target-fixed markers with Gaussian pixel noise, Colagrossi et al. 2021 eqs. 26-30"
  generationTool="cislunar-gnc fmi2 export layer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="StereoCamera"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="px">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logInfo" description="Informational messages from the model and the FMI layer"/>
    <Category name="logStatusWarning" description="Messages reported with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages reported with fmi2Discard (always logged)"/>
    <Category name="logStatusError" description="Messages reported with fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Messages reported with fmi2Fatal (always logged)"/>
    <Category name="logAll" description="All categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="1.0"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="focal_length" valueReference="0" description="focal length f of both cameras (paper 5.2.3)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="pixel_pitch" valueReference="1" description="pixel pitch; f_px = focal_length / pixel_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="5.5e-6"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="image.width" valueReference="2" description="image width, pixels" causality="parameter" variability="fixed">
      <Integer start="2048"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="image.height" valueReference="3" description="image height, pixels" causality="parameter" variability="fixed">
      <Integer start="2048"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="principal_point[1]" valueReference="4" description="principal point (u, v), pixels from the image corner" causality="parameter" variability="fixed">
      <Real unit="px" start="1024.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="principal_point[2]" valueReference="5" description="principal point (u, v), pixels from the image corner" causality="parameter" variability="fixed">
      <Real unit="px" start="1024.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="baseline" valueReference="6" description="stereo baseline b: right camera centre at -b along the left camera x axis (eq. 28)" causality="parameter" variability="fixed">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="mount.q[1]" valueReference="7" description="left camera to chaser body rotation q_CK, scalar last" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="mount.q[2]" valueReference="8" description="left camera to chaser body rotation q_CK, scalar last" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="mount.q[3]" valueReference="9" description="left camera to chaser body rotation q_CK, scalar last" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="mount.q[4]" valueReference="10" description="left camera to chaser body rotation q_CK, scalar last" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="mount.r[1]" valueReference="11" description="left camera centre of projection in chaser body axes" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="mount.r[2]" valueReference="12" description="left camera centre of projection in chaser body axes" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="mount.r[3]" valueReference="13" description="left camera centre of projection in chaser body axes" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="fov_limit" valueReference="14" description="markers projecting outside either image are invalid" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="markers.count" valueReference="15" description="number of target markers (&lt;= 64 slots)" causality="parameter" variability="fixed">
      <Integer start="25"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="markers.seed" valueReference="16" description="seed of the uniform marker draw (ChaCha8)" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="markers.file" valueReference="17" description="marker file (x y z per line, m, target body axes); empty = random draw" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="markers.lo[1]" valueReference="18" description="lower corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="-1.2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="markers.lo[2]" valueReference="19" description="lower corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="-2.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="markers.lo[3]" valueReference="20" description="lower corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="-1.2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="markers.hi[1]" valueReference="21" description="upper corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="markers.hi[2]" valueReference="22" description="upper corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="2.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="markers.hi[3]" valueReference="23" description="upper corner of the marker box (paper 5.2.4)" causality="parameter" variability="fixed">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="marker[1].P[1]" valueReference="24" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="marker[1].P[2]" valueReference="25" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="marker[1].P[3]" valueReference="26" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="marker[2].P[1]" valueReference="27" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="marker[2].P[2]" valueReference="28" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="marker[2].P[3]" valueReference="29" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="marker[3].P[1]" valueReference="30" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="marker[3].P[2]" valueReference="31" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="marker[3].P[3]" valueReference="32" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="marker[4].P[1]" valueReference="33" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="marker[4].P[2]" valueReference="34" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="marker[4].P[3]" valueReference="35" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="marker[5].P[1]" valueReference="36" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="marker[5].P[2]" valueReference="37" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="marker[5].P[3]" valueReference="38" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="marker[6].P[1]" valueReference="39" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="marker[6].P[2]" valueReference="40" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="marker[6].P[3]" valueReference="41" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="marker[7].P[1]" valueReference="42" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="marker[7].P[2]" valueReference="43" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="marker[7].P[3]" valueReference="44" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="marker[8].P[1]" valueReference="45" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="marker[8].P[2]" valueReference="46" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="marker[8].P[3]" valueReference="47" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="marker[9].P[1]" valueReference="48" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="marker[9].P[2]" valueReference="49" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="marker[9].P[3]" valueReference="50" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="marker[10].P[1]" valueReference="51" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="marker[10].P[2]" valueReference="52" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="marker[10].P[3]" valueReference="53" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="marker[11].P[1]" valueReference="54" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="marker[11].P[2]" valueReference="55" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="marker[11].P[3]" valueReference="56" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="marker[12].P[1]" valueReference="57" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="marker[12].P[2]" valueReference="58" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="marker[12].P[3]" valueReference="59" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="marker[13].P[1]" valueReference="60" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="marker[13].P[2]" valueReference="61" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="marker[13].P[3]" valueReference="62" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="marker[14].P[1]" valueReference="63" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="marker[14].P[2]" valueReference="64" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="marker[14].P[3]" valueReference="65" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="marker[15].P[1]" valueReference="66" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="marker[15].P[2]" valueReference="67" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="marker[15].P[3]" valueReference="68" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="marker[16].P[1]" valueReference="69" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="marker[16].P[2]" valueReference="70" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="marker[16].P[3]" valueReference="71" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="marker[17].P[1]" valueReference="72" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="marker[17].P[2]" valueReference="73" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="marker[17].P[3]" valueReference="74" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="marker[18].P[1]" valueReference="75" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="marker[18].P[2]" valueReference="76" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="marker[18].P[3]" valueReference="77" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="marker[19].P[1]" valueReference="78" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="marker[19].P[2]" valueReference="79" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="marker[19].P[3]" valueReference="80" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="marker[20].P[1]" valueReference="81" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="marker[20].P[2]" valueReference="82" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="marker[20].P[3]" valueReference="83" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="marker[21].P[1]" valueReference="84" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="marker[21].P[2]" valueReference="85" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="marker[21].P[3]" valueReference="86" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="marker[22].P[1]" valueReference="87" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="marker[22].P[2]" valueReference="88" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="marker[22].P[3]" valueReference="89" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="marker[23].P[1]" valueReference="90" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="marker[23].P[2]" valueReference="91" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="marker[23].P[3]" valueReference="92" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="marker[24].P[1]" valueReference="93" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="marker[24].P[2]" valueReference="94" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="marker[24].P[3]" valueReference="95" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="marker[25].P[1]" valueReference="96" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="marker[25].P[2]" valueReference="97" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="marker[25].P[3]" valueReference="98" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="marker[26].P[1]" valueReference="99" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="marker[26].P[2]" valueReference="100" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="marker[26].P[3]" valueReference="101" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="marker[27].P[1]" valueReference="102" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="marker[27].P[2]" valueReference="103" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="marker[27].P[3]" valueReference="104" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="marker[28].P[1]" valueReference="105" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="marker[28].P[2]" valueReference="106" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="marker[28].P[3]" valueReference="107" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="marker[29].P[1]" valueReference="108" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="marker[29].P[2]" valueReference="109" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="marker[29].P[3]" valueReference="110" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="marker[30].P[1]" valueReference="111" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="marker[30].P[2]" valueReference="112" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="marker[30].P[3]" valueReference="113" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="marker[31].P[1]" valueReference="114" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="marker[31].P[2]" valueReference="115" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="marker[31].P[3]" valueReference="116" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="marker[32].P[1]" valueReference="117" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="marker[32].P[2]" valueReference="118" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="marker[32].P[3]" valueReference="119" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="marker[33].P[1]" valueReference="120" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="marker[33].P[2]" valueReference="121" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="marker[33].P[3]" valueReference="122" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="marker[34].P[1]" valueReference="123" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="marker[34].P[2]" valueReference="124" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="marker[34].P[3]" valueReference="125" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="marker[35].P[1]" valueReference="126" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="marker[35].P[2]" valueReference="127" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="marker[35].P[3]" valueReference="128" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="marker[36].P[1]" valueReference="129" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="marker[36].P[2]" valueReference="130" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="marker[36].P[3]" valueReference="131" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="marker[37].P[1]" valueReference="132" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="marker[37].P[2]" valueReference="133" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="marker[37].P[3]" valueReference="134" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="marker[38].P[1]" valueReference="135" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="marker[38].P[2]" valueReference="136" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="marker[38].P[3]" valueReference="137" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="marker[39].P[1]" valueReference="138" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="marker[39].P[2]" valueReference="139" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="marker[39].P[3]" valueReference="140" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="marker[40].P[1]" valueReference="141" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="marker[40].P[2]" valueReference="142" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="marker[40].P[3]" valueReference="143" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="marker[41].P[1]" valueReference="144" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="marker[41].P[2]" valueReference="145" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="marker[41].P[3]" valueReference="146" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="marker[42].P[1]" valueReference="147" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="marker[42].P[2]" valueReference="148" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="marker[42].P[3]" valueReference="149" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="marker[43].P[1]" valueReference="150" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="marker[43].P[2]" valueReference="151" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="marker[43].P[3]" valueReference="152" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="marker[44].P[1]" valueReference="153" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="marker[44].P[2]" valueReference="154" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="marker[44].P[3]" valueReference="155" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="marker[45].P[1]" valueReference="156" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="marker[45].P[2]" valueReference="157" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="marker[45].P[3]" valueReference="158" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="marker[46].P[1]" valueReference="159" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="marker[46].P[2]" valueReference="160" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="marker[46].P[3]" valueReference="161" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="marker[47].P[1]" valueReference="162" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="marker[47].P[2]" valueReference="163" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="marker[47].P[3]" valueReference="164" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="marker[48].P[1]" valueReference="165" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="marker[48].P[2]" valueReference="166" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="marker[48].P[3]" valueReference="167" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="marker[49].P[1]" valueReference="168" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="marker[49].P[2]" valueReference="169" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="marker[49].P[3]" valueReference="170" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="marker[50].P[1]" valueReference="171" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="marker[50].P[2]" valueReference="172" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="marker[50].P[3]" valueReference="173" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="marker[51].P[1]" valueReference="174" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="marker[51].P[2]" valueReference="175" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="marker[51].P[3]" valueReference="176" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="marker[52].P[1]" valueReference="177" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="marker[52].P[2]" valueReference="178" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="marker[52].P[3]" valueReference="179" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="marker[53].P[1]" valueReference="180" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="marker[53].P[2]" valueReference="181" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="marker[53].P[3]" valueReference="182" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="marker[54].P[1]" valueReference="183" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="marker[54].P[2]" valueReference="184" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="marker[54].P[3]" valueReference="185" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="marker[55].P[1]" valueReference="186" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="marker[55].P[2]" valueReference="187" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="marker[55].P[3]" valueReference="188" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="marker[56].P[1]" valueReference="189" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="marker[56].P[2]" valueReference="190" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="marker[56].P[3]" valueReference="191" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="marker[57].P[1]" valueReference="192" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="marker[57].P[2]" valueReference="193" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="marker[57].P[3]" valueReference="194" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="marker[58].P[1]" valueReference="195" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="marker[58].P[2]" valueReference="196" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="marker[58].P[3]" valueReference="197" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="marker[59].P[1]" valueReference="198" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="marker[59].P[2]" valueReference="199" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="marker[59].P[3]" valueReference="200" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="marker[60].P[1]" valueReference="201" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="marker[60].P[2]" valueReference="202" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="marker[60].P[3]" valueReference="203" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="marker[61].P[1]" valueReference="204" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="marker[61].P[2]" valueReference="205" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="marker[61].P[3]" valueReference="206" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="marker[62].P[1]" valueReference="207" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="marker[62].P[2]" valueReference="208" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="marker[62].P[3]" valueReference="209" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="marker[63].P[1]" valueReference="210" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="marker[63].P[2]" valueReference="211" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="marker[63].P[3]" valueReference="212" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="marker[64].P[1]" valueReference="213" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="marker[64].P[2]" valueReference="214" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="marker[64].P[3]" valueReference="215" description="marker position in target body axes (NaN for an unused slot)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="sigma_pix" valueReference="216" description="standard deviation of the Gaussian pixel noise on each coordinate" causality="parameter" variability="fixed">
      <Real unit="px" start="1.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="noise.seed" valueReference="217" description="seed of the pixel-noise ChaCha8 generator" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="noise.stream" valueReference="218" description="ChaCha8 stream of the pixel noise (one per Monte Carlo run)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="rate" valueReference="219" description="measurement rate: samples at t = k / rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1.0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="rel.x[1]" valueReference="220" description="truth relative position r_C - r_T, inertial axes" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="rel.x[2]" valueReference="221" description="truth relative position r_C - r_T, inertial axes" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="rel.x[3]" valueReference="222" description="truth relative position r_C - r_T, inertial axes" causality="input" variability="continuous">
      <Real unit="m" start="-50.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="chaser.q[1]" valueReference="223" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="chaser.q[2]" valueReference="224" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="chaser.q[3]" valueReference="225" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="chaser.q[4]" valueReference="226" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="target.q[1]" valueReference="227" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="target.q[2]" valueReference="228" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="target.q[3]" valueReference="229" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="target.q[4]" valueReference="230" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="meas.t" valueReference="231" description="time tag of the current measurement" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="meas.k" valueReference="232" description="sample counter of the current measurement (0 at t = 0)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="meas.count" valueReference="233" description="number of valid markers in the current measurement" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="meas[1].uL" valueReference="234" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="meas[1].vL" valueReference="235" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="meas[1].uR" valueReference="236" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="meas[1].vR" valueReference="237" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="meas[1].valid" valueReference="238" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="meas[2].uL" valueReference="239" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="meas[2].vL" valueReference="240" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="meas[2].uR" valueReference="241" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="meas[2].vR" valueReference="242" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="meas[2].valid" valueReference="243" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="meas[3].uL" valueReference="244" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="meas[3].vL" valueReference="245" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="meas[3].uR" valueReference="246" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="meas[3].vR" valueReference="247" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="meas[3].valid" valueReference="248" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="meas[4].uL" valueReference="249" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="meas[4].vL" valueReference="250" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="meas[4].uR" valueReference="251" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="meas[4].vR" valueReference="252" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="meas[4].valid" valueReference="253" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="meas[5].uL" valueReference="254" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="meas[5].vL" valueReference="255" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="meas[5].uR" valueReference="256" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="meas[5].vR" valueReference="257" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="meas[5].valid" valueReference="258" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="meas[6].uL" valueReference="259" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="meas[6].vL" valueReference="260" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="meas[6].uR" valueReference="261" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="meas[6].vR" valueReference="262" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="meas[6].valid" valueReference="263" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="meas[7].uL" valueReference="264" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="meas[7].vL" valueReference="265" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="meas[7].uR" valueReference="266" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="meas[7].vR" valueReference="267" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="meas[7].valid" valueReference="268" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="meas[8].uL" valueReference="269" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="meas[8].vL" valueReference="270" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="meas[8].uR" valueReference="271" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="meas[8].vR" valueReference="272" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="meas[8].valid" valueReference="273" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="meas[9].uL" valueReference="274" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="meas[9].vL" valueReference="275" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="meas[9].uR" valueReference="276" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="meas[9].vR" valueReference="277" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="meas[9].valid" valueReference="278" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="meas[10].uL" valueReference="279" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="meas[10].vL" valueReference="280" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="meas[10].uR" valueReference="281" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="meas[10].vR" valueReference="282" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="meas[10].valid" valueReference="283" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="meas[11].uL" valueReference="284" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="meas[11].vL" valueReference="285" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="meas[11].uR" valueReference="286" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="meas[11].vR" valueReference="287" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="meas[11].valid" valueReference="288" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="meas[12].uL" valueReference="289" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="meas[12].vL" valueReference="290" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="meas[12].uR" valueReference="291" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="meas[12].vR" valueReference="292" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="meas[12].valid" valueReference="293" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="meas[13].uL" valueReference="294" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="meas[13].vL" valueReference="295" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="meas[13].uR" valueReference="296" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="meas[13].vR" valueReference="297" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="meas[13].valid" valueReference="298" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="meas[14].uL" valueReference="299" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="meas[14].vL" valueReference="300" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="meas[14].uR" valueReference="301" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="meas[14].vR" valueReference="302" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="meas[14].valid" valueReference="303" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="meas[15].uL" valueReference="304" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="meas[15].vL" valueReference="305" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="meas[15].uR" valueReference="306" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="meas[15].vR" valueReference="307" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="meas[15].valid" valueReference="308" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="meas[16].uL" valueReference="309" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="meas[16].vL" valueReference="310" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="meas[16].uR" valueReference="311" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="meas[16].vR" valueReference="312" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="meas[16].valid" valueReference="313" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="meas[17].uL" valueReference="314" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="meas[17].vL" valueReference="315" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="meas[17].uR" valueReference="316" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="meas[17].vR" valueReference="317" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="meas[17].valid" valueReference="318" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="meas[18].uL" valueReference="319" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="meas[18].vL" valueReference="320" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="meas[18].uR" valueReference="321" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="meas[18].vR" valueReference="322" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="meas[18].valid" valueReference="323" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="meas[19].uL" valueReference="324" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="meas[19].vL" valueReference="325" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="meas[19].uR" valueReference="326" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="meas[19].vR" valueReference="327" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="meas[19].valid" valueReference="328" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="meas[20].uL" valueReference="329" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="meas[20].vL" valueReference="330" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="meas[20].uR" valueReference="331" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="meas[20].vR" valueReference="332" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="meas[20].valid" valueReference="333" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="meas[21].uL" valueReference="334" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="meas[21].vL" valueReference="335" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="meas[21].uR" valueReference="336" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="meas[21].vR" valueReference="337" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="meas[21].valid" valueReference="338" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="meas[22].uL" valueReference="339" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="meas[22].vL" valueReference="340" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="meas[22].uR" valueReference="341" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="meas[22].vR" valueReference="342" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="meas[22].valid" valueReference="343" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="meas[23].uL" valueReference="344" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="meas[23].vL" valueReference="345" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="meas[23].uR" valueReference="346" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="meas[23].vR" valueReference="347" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="meas[23].valid" valueReference="348" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="meas[24].uL" valueReference="349" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="meas[24].vL" valueReference="350" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="meas[24].uR" valueReference="351" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="meas[24].vR" valueReference="352" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="meas[24].valid" valueReference="353" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="meas[25].uL" valueReference="354" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="meas[25].vL" valueReference="355" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="meas[25].uR" valueReference="356" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="meas[25].vR" valueReference="357" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="meas[25].valid" valueReference="358" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="meas[26].uL" valueReference="359" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="meas[26].vL" valueReference="360" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="meas[26].uR" valueReference="361" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="meas[26].vR" valueReference="362" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="meas[26].valid" valueReference="363" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="meas[27].uL" valueReference="364" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="meas[27].vL" valueReference="365" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="meas[27].uR" valueReference="366" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="meas[27].vR" valueReference="367" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="meas[27].valid" valueReference="368" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="meas[28].uL" valueReference="369" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="meas[28].vL" valueReference="370" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="meas[28].uR" valueReference="371" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="meas[28].vR" valueReference="372" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="meas[28].valid" valueReference="373" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="meas[29].uL" valueReference="374" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="meas[29].vL" valueReference="375" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="meas[29].uR" valueReference="376" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="meas[29].vR" valueReference="377" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="meas[29].valid" valueReference="378" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="meas[30].uL" valueReference="379" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="meas[30].vL" valueReference="380" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="meas[30].uR" valueReference="381" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="meas[30].vR" valueReference="382" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="meas[30].valid" valueReference="383" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="meas[31].uL" valueReference="384" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="meas[31].vL" valueReference="385" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="meas[31].uR" valueReference="386" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="meas[31].vR" valueReference="387" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="meas[31].valid" valueReference="388" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="meas[32].uL" valueReference="389" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="meas[32].vL" valueReference="390" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="meas[32].uR" valueReference="391" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="meas[32].vR" valueReference="392" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="meas[32].valid" valueReference="393" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="meas[33].uL" valueReference="394" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="meas[33].vL" valueReference="395" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="meas[33].uR" valueReference="396" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="meas[33].vR" valueReference="397" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="meas[33].valid" valueReference="398" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="meas[34].uL" valueReference="399" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="meas[34].vL" valueReference="400" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="meas[34].uR" valueReference="401" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="meas[34].vR" valueReference="402" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="meas[34].valid" valueReference="403" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="meas[35].uL" valueReference="404" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="meas[35].vL" valueReference="405" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="meas[35].uR" valueReference="406" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="meas[35].vR" valueReference="407" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="meas[35].valid" valueReference="408" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="meas[36].uL" valueReference="409" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="meas[36].vL" valueReference="410" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="meas[36].uR" valueReference="411" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="meas[36].vR" valueReference="412" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="meas[36].valid" valueReference="413" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="meas[37].uL" valueReference="414" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="meas[37].vL" valueReference="415" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="meas[37].uR" valueReference="416" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="meas[37].vR" valueReference="417" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="meas[37].valid" valueReference="418" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="meas[38].uL" valueReference="419" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="meas[38].vL" valueReference="420" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="meas[38].uR" valueReference="421" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="meas[38].vR" valueReference="422" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="meas[38].valid" valueReference="423" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="meas[39].uL" valueReference="424" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="meas[39].vL" valueReference="425" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="meas[39].uR" valueReference="426" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="meas[39].vR" valueReference="427" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="meas[39].valid" valueReference="428" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="meas[40].uL" valueReference="429" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="meas[40].vL" valueReference="430" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="meas[40].uR" valueReference="431" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="meas[40].vR" valueReference="432" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="meas[40].valid" valueReference="433" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="meas[41].uL" valueReference="434" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="meas[41].vL" valueReference="435" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="meas[41].uR" valueReference="436" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="meas[41].vR" valueReference="437" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="meas[41].valid" valueReference="438" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="meas[42].uL" valueReference="439" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="meas[42].vL" valueReference="440" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="meas[42].uR" valueReference="441" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="meas[42].vR" valueReference="442" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="meas[42].valid" valueReference="443" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="meas[43].uL" valueReference="444" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="meas[43].vL" valueReference="445" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="meas[43].uR" valueReference="446" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="meas[43].vR" valueReference="447" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="meas[43].valid" valueReference="448" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="meas[44].uL" valueReference="449" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="meas[44].vL" valueReference="450" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="meas[44].uR" valueReference="451" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="meas[44].vR" valueReference="452" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="meas[44].valid" valueReference="453" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="meas[45].uL" valueReference="454" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="meas[45].vL" valueReference="455" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="meas[45].uR" valueReference="456" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="meas[45].vR" valueReference="457" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="meas[45].valid" valueReference="458" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="meas[46].uL" valueReference="459" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="meas[46].vL" valueReference="460" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="meas[46].uR" valueReference="461" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="meas[46].vR" valueReference="462" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="meas[46].valid" valueReference="463" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="meas[47].uL" valueReference="464" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="meas[47].vL" valueReference="465" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="meas[47].uR" valueReference="466" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="meas[47].vR" valueReference="467" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="meas[47].valid" valueReference="468" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="meas[48].uL" valueReference="469" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="meas[48].vL" valueReference="470" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="meas[48].uR" valueReference="471" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="meas[48].vR" valueReference="472" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="meas[48].valid" valueReference="473" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="meas[49].uL" valueReference="474" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="meas[49].vL" valueReference="475" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="meas[49].uR" valueReference="476" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="meas[49].vR" valueReference="477" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="meas[49].valid" valueReference="478" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="meas[50].uL" valueReference="479" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="meas[50].vL" valueReference="480" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="meas[50].uR" valueReference="481" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="meas[50].vR" valueReference="482" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="meas[50].valid" valueReference="483" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="meas[51].uL" valueReference="484" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="meas[51].vL" valueReference="485" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="meas[51].uR" valueReference="486" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="meas[51].vR" valueReference="487" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="meas[51].valid" valueReference="488" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="meas[52].uL" valueReference="489" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="meas[52].vL" valueReference="490" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="meas[52].uR" valueReference="491" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="meas[52].vR" valueReference="492" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="meas[52].valid" valueReference="493" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="meas[53].uL" valueReference="494" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="meas[53].vL" valueReference="495" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="meas[53].uR" valueReference="496" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="meas[53].vR" valueReference="497" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="meas[53].valid" valueReference="498" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="meas[54].uL" valueReference="499" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="meas[54].vL" valueReference="500" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="meas[54].uR" valueReference="501" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="meas[54].vR" valueReference="502" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="meas[54].valid" valueReference="503" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="meas[55].uL" valueReference="504" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="meas[55].vL" valueReference="505" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="meas[55].uR" valueReference="506" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="meas[55].vR" valueReference="507" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="meas[55].valid" valueReference="508" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="meas[56].uL" valueReference="509" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="meas[56].vL" valueReference="510" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="meas[56].uR" valueReference="511" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="meas[56].vR" valueReference="512" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="meas[56].valid" valueReference="513" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="meas[57].uL" valueReference="514" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="meas[57].vL" valueReference="515" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="meas[57].uR" valueReference="516" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="meas[57].vR" valueReference="517" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="meas[57].valid" valueReference="518" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="meas[58].uL" valueReference="519" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="meas[58].vL" valueReference="520" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="meas[58].uR" valueReference="521" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="meas[58].vR" valueReference="522" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="meas[58].valid" valueReference="523" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="meas[59].uL" valueReference="524" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="meas[59].vL" valueReference="525" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="meas[59].uR" valueReference="526" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="meas[59].vR" valueReference="527" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="meas[59].valid" valueReference="528" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="meas[60].uL" valueReference="529" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="meas[60].vL" valueReference="530" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="meas[60].uR" valueReference="531" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="meas[60].vR" valueReference="532" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="meas[60].valid" valueReference="533" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="meas[61].uL" valueReference="534" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="meas[61].vL" valueReference="535" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="meas[61].uR" valueReference="536" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="meas[61].vR" valueReference="537" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="meas[61].valid" valueReference="538" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="meas[62].uL" valueReference="539" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="meas[62].vL" valueReference="540" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="meas[62].uR" valueReference="541" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="meas[62].vR" valueReference="542" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="meas[62].valid" valueReference="543" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="meas[63].uL" valueReference="544" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="meas[63].vL" valueReference="545" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="meas[63].uR" valueReference="546" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="meas[63].vR" valueReference="547" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="meas[63].valid" valueReference="548" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="meas[64].uL" valueReference="549" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="meas[64].vL" valueReference="550" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="meas[64].uR" valueReference="551" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="meas[64].vR" valueReference="552" description="stereo pixel coordinate of the marker (-1 when not valid)" causality="output" variability="continuous">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="meas[64].valid" valueReference="553" description="the marker is in front of both cameras and inside both images" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="markers.checksum" valueReference="554" description="fingerprint of the marker map imaged (FNV-1a 32 of the coordinates; connect to the navigation&apos;s markers.checksum)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="time" valueReference="555" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="sample.inputs_at_end" valueReference="556" description="true: the inputs of doStep(t, h) hold the truth at t + h (a Gauss-Seidel master stepping the plant before the camera), a sample instant in (t, t + h] is sampled and tagged t + h; false: they hold the truth at t (FMI&apos;s convention, Jacobi masters), a sample instant in [t, t + h) is sampled and tagged t (readme: Time tags)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="294" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="295" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="296" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="297" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="298" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="301" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="304" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="305" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="307" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="311" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="314" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="315" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="316" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="317" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="318" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="319" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="320" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="321" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="322" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="323" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="331" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="332" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="333" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="334" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="335" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="336" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="337" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="338" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="339" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="340" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="341" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="342" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="343" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="344" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="345" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="346" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="347" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="349" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="350" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="351" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="352" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="353" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="354" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="370" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="371" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="372" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="373" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="374" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="375" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="376" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="377" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="378" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="379" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="380" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="381" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="382" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="383" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="384" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="385" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="386" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="387" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="388" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="389" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="390" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="391" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="392" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="393" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="394" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="395" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="396" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="397" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="398" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="399" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="400" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="401" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="402" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="403" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="404" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="405" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="406" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="407" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="408" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="409" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="412" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="414" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="415" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="416" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="417" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="418" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="419" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="420" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="421" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="422" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="423" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="424" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="425" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="426" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="427" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="428" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="429" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="430" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="431" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="435" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="436" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="437" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="438" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="439" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="440" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="441" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="442" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="443" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="444" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="445" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="446" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="447" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="448" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="449" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="450" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="451" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="452" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="453" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="454" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="455" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="456" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="457" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="458" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="495" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="502" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="503" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="504" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="505" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="506" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="507" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="508" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="509" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="510" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="511" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="512" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="513" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="514" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="515" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="516" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="517" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="518" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="519" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="520" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="521" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="522" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="523" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="524" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="525" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="526" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="527" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="528" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="529" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="530" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="531" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="532" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="533" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="534" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="535" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="536" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="537" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="538" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="539" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="540" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="541" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="542" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="543" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="544" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="545" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="546" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="547" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="548" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="549" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="550" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="551" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="552" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="553" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="554" dependencies="221 222 223 224 225 226 227 228 229 230 231" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="555" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="337" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="339" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="341" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="343" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="345" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="347" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="349" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="350" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="351" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="352" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="353" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="354" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="370" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="371" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="372" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="373" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="374" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="375" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="376" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="377" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="378" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="379" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="380" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="381" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="382" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="383" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="384" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="385" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="386" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="387" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="388" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="389" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="390" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="391" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="392" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="393" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="394" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="395" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="396" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="397" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="398" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="399" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="401" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="407" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="411" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="413" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="415" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="431" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="447" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="449" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="453" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="455" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="499" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="501" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="503" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="505" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="507" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="509" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="511" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="513" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="515" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="516" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="517" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="518" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="519" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="520" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="521" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="522" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="523" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="524" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="525" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="526" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="527" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="528" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="529" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="530" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="531" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="532" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="533" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="534" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="535" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="536" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="537" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="538" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="539" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="540" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="541" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="542" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="543" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="544" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="545" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="546" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="547" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="548" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="549" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="550" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="551" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="552" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="553" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="554" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="555" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 556 557" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
