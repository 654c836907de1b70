<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="AttitudeSensors"
  guid="{549670a4-15dd-8984-81bc-23de344aec14}"
  description="Chaser star tracker and gyro with a multiplicative EKF, and the target&apos;s attitude telemetry over the cross-link (issue 9)"
  generationTool="cislunar-gnc fmi2 export layer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="AttitudeSensors"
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
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <ScalarVariable name="noise.seed" valueReference="0" description="seed of the ChaCha8 generators of all sensor noise" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="noise.stream" valueReference="1" description="ChaCha8 stream (one per Monte Carlo run); gyro, star tracker, telemetry and accelerometer use 4 stream + 0, 1, 2, 3" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="st.boresight[1]" valueReference="2" description="star tracker boresight, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="st.boresight[2]" valueReference="3" description="star tracker boresight, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="st.boresight[3]" valueReference="4" description="star tracker boresight, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="1" start="-1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="st.sigma_cross" valueReference="5" description="star tracker 1 sigma noise across the boresight" causality="parameter" variability="fixed">
      <Real unit="rad" start="2.42406840554768e-5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="st.sigma_about" valueReference="6" description="star tracker 1 sigma noise about the boresight" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0001454441043328608"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="st.rate" valueReference="7" description="star tracker rate: samples at t = k / rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="st.max_rate" valueReference="8" description="star tracker tracking limit: no valid solution above this body rate" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.035"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="gyro.arw" valueReference="9" description="gyro angle random walk sigma_v, rad/sqrt(s)" causality="parameter" variability="fixed">
      <Real start="2.9088820866572164e-5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="gyro.rrw" valueReference="10" description="gyro bias rate random walk sigma_u, rad/s^(3/2) (bias instability model)" causality="parameter" variability="fixed">
      <Real start="8.080228018492267e-8"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="gyro.bias0[1]" valueReference="11" description="true gyro bias at t = 0, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="4.84813681109536e-6"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="gyro.bias0[2]" valueReference="12" description="true gyro bias at t = 0, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="-4.84813681109536e-6"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="gyro.bias0[3]" valueReference="13" description="true gyro bias at t = 0, chaser body axes" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="2.42406840554768e-6"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="accel.bias[1]" valueReference="14" description="accelerometer constant bias, chaser body axes (30 ug class: navigation grade, Groves 2013 section 4.4)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0.0002941995"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="accel.bias[2]" valueReference="15" description="accelerometer constant bias, chaser body axes (30 ug class: navigation grade, Groves 2013 section 4.4)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="-0.0002941995"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="accel.bias[3]" valueReference="16" description="accelerometer constant bias, chaser body axes (30 ug class: navigation grade, Groves 2013 section 4.4)" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="0.00014709975"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="accel.vrw" valueReference="17" description="accelerometer velocity random walk, m/s/sqrt(s) (0.03 m/s/sqrt(h): navigation grade, Groves 2013 section 4.4)" causality="parameter" variability="fixed">
      <Real start="0.0005"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="filter.sigma_bias0" valueReference="18" description="filter: 1 sigma of the initial gyro bias (estimate starts at 0)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="1.454441043328608e-5"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="filter.max_sigma" valueReference="19" description="chaser.valid only while every sigma.theta is at most this" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.001"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tlm.rate" valueReference="20" description="target telemetry rate: frames at t = k / rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tlm.sigma_q" valueReference="21" description="target telemetry 1 sigma attitude error per target axis" causality="parameter" variability="fixed">
      <Real unit="rad" start="4.84813681109536e-5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="tlm.sigma_w" valueReference="22" description="target telemetry 1 sigma rate error per target axis" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="3e-6"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="chaser.q[1]" valueReference="23" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="chaser.q[2]" valueReference="24" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="chaser.q[3]" valueReference="25" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="chaser.q[4]" valueReference="26" description="truth chaser attitude q_IC, scalar last" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="chaser.w[1]" valueReference="27" description="truth chaser body rate, chaser axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="chaser.w[2]" valueReference="28" description="truth chaser body rate, chaser axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="chaser.w[3]" valueReference="29" description="truth chaser body rate, chaser axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="target.q[1]" valueReference="30" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="target.q[2]" valueReference="31" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="target.q[3]" valueReference="32" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="target.q[4]" valueReference="33" description="truth target attitude q_IT, scalar last" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="target.w[1]" valueReference="34" description="truth target body rate, target axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="target.w[2]" valueReference="35" description="truth target body rate, target axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="target.w[3]" valueReference="36" description="truth target body rate, target axes" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="chaser.f_ng[1]" valueReference="37" description="truth chaser non-gravitational acceleration, mean over the step, MCI (CislunarDynamics chaser.f_ng)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="chaser.f_ng[2]" valueReference="38" description="truth chaser non-gravitational acceleration, mean over the step, MCI (CislunarDynamics chaser.f_ng)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="chaser.f_ng[3]" valueReference="39" description="truth chaser non-gravitational acceleration, mean over the step, MCI (CislunarDynamics chaser.f_ng)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="chaser.q_est[1]" valueReference="40" description="MEKF chaser attitude q_IC, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="chaser.q_est[2]" valueReference="41" description="MEKF chaser attitude q_IC, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="chaser.q_est[3]" valueReference="42" description="MEKF chaser attitude q_IC, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="chaser.q_est[4]" valueReference="43" description="MEKF chaser attitude q_IC, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="chaser.w_est[1]" valueReference="44" description="bias-corrected gyro rate, mean over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="chaser.w_est[2]" valueReference="45" description="bias-corrected gyro rate, mean over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="chaser.w_est[3]" valueReference="46" description="bias-corrected gyro rate, mean over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="chaser.valid" valueReference="47" description="chaser estimate usable: input valid, filter initialised, sigma within max" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="sigma.theta[1]" valueReference="48" description="MEKF 1 sigma attitude error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="sigma.theta[2]" valueReference="49" description="MEKF 1 sigma attitude error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="sigma.theta[3]" valueReference="50" description="MEKF 1 sigma attitude error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="gyro.bias_est[1]" valueReference="51" description="MEKF gyro bias estimate, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="gyro.bias_est[2]" valueReference="52" description="MEKF gyro bias estimate, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="gyro.bias_est[3]" valueReference="53" description="MEKF gyro bias estimate, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="sigma.bias[1]" valueReference="54" description="MEKF 1 sigma gyro bias error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="sigma.bias[2]" valueReference="55" description="MEKF 1 sigma gyro bias error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="sigma.bias[3]" valueReference="56" description="MEKF 1 sigma gyro bias error per chaser axis" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="gyro.w[1]" valueReference="57" description="raw gyro mean rate over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="gyro.w[2]" valueReference="58" description="raw gyro mean rate over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="gyro.w[3]" valueReference="59" description="raw gyro mean rate over the last step, chaser axes" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="imu.f[1]" valueReference="60" description="accelerometer: measured specific force, mean over the interval imu.t - imu.dt .. imu.t, chaser axes" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="imu.f[2]" valueReference="61" description="accelerometer: measured specific force, mean over the interval imu.t - imu.dt .. imu.t, chaser axes" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="imu.f[3]" valueReference="62" description="accelerometer: measured specific force, mean over the interval imu.t - imu.dt .. imu.t, chaser axes" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="imu.t" valueReference="63" description="end of the interval of imu.f (-1 before the first)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="imu.dt" valueReference="64" description="length of the interval of imu.f (0 before the first)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="st.t" valueReference="65" description="time tag of the last star tracker sample (-1 before the first)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="st.q[1]" valueReference="66" description="raw star tracker attitude q_IC of the last valid sample, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="st.q[2]" valueReference="67" description="raw star tracker attitude q_IC of the last valid sample, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="st.q[3]" valueReference="68" description="raw star tracker attitude q_IC of the last valid sample, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="st.q[4]" valueReference="69" description="raw star tracker attitude q_IC of the last valid sample, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="st.valid" valueReference="70" description="the last star tracker sample gave an attitude" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="chaser.bad_inputs" valueReference="71" description="steps whose chaser.q/chaser.w sample was rejected (logged)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="target.q_tlm[1]" valueReference="72" description="target attitude q_IT received over the cross-link, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="target.q_tlm[2]" valueReference="73" description="target attitude q_IT received over the cross-link, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="target.q_tlm[3]" valueReference="74" description="target attitude q_IT received over the cross-link, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="target.q_tlm[4]" valueReference="75" description="target attitude q_IT received over the cross-link, scalar last" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="target.w_tlm[1]" valueReference="76" description="target body rate received over the cross-link" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="target.w_tlm[2]" valueReference="77" description="target body rate received over the cross-link" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="target.w_tlm[3]" valueReference="78" description="target body rate received over the cross-link" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="target.valid" valueReference="79" description="the last telemetry frame holds a valid target attitude" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tlm.t" valueReference="80" description="time tag of the last telemetry frame (-1 before the first)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="target.bad_inputs" valueReference="81" description="telemetry frames whose target.q/target.w sample was rejected (logged)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="41" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="24 25 26 27 28 29 30 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="24 25 26 27 28 29 30 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="24 25 26 27 28 29 30 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="24 25 26 27 28 29 30 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="24 25 26 27 28 29 30 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="24 25 26 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
