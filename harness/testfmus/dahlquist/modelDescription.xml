<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Dahlquist"
  guid="{7432b363-7ac7-89bf-bef7-bbc91ab7743d}"
  description="Test FMU: x&apos; = -k x + u, exact steps, steps longer than h_max discarded"
  generationTool="cislunar-gnc fmi2 export layer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="Dahlquist"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.5"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k" valueReference="1" description="decay rate k of x&apos; = -k x + u, &gt; 0" causality="parameter" variability="fixed">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x0" valueReference="2" description="initial state x(t0)" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="h_max" valueReference="3" description="longest step taken; a longer one is discarded (fmi2Discard)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u" valueReference="4" description="forcing u, held over each step" causality="input" variability="continuous">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="x" valueReference="5" description="state x" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
