<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ISRQuantitiesOverTime" class="vtkISRQuantitiesOverTime" label="ISR Quantities Over Time">
      <Documentation short_help="The vessel's quantities at every time step, as a table."
                     long_help="Lumen volume, the narrowest cross-section and where it is, the reference area, percent area stenosis, the neointima volume, and each array's area-weighted mean and percentiles per element, a row a time step.">
        Reads every time step of its input (a scene reader's output, or any series whose blocks
        are named after the elements) and measures the blocks named Lumen Element, Stent Element
        and Neointima Element with the rules of docs/quantities.md; the columns are those of
        `isr stats --csv`. Plot a column against "time" in a Line Chart View.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject"/>
        </DataTypeDomain>
        <Documentation>The elements' surfaces over time: a composite data set with named blocks.</Documentation>
      </InputProperty>
      <StringVectorProperty name="LumenElement" label="Lumen Element" command="SetLumenElement" number_of_elements="1"
                            default_values="lumen">
        <Documentation>The block measured as the lumen (required).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="StentElement" label="Stent Element" command="SetStentElement" number_of_elements="1"
                            default_values="stent">
        <Documentation>The block measured as the stent: its extent is the stented segment.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NeointimaElement" label="Neointima Element" command="SetNeointimaElement"
                            number_of_elements="1" default_values="neointima">
        <Documentation>The block measured as the neointima; without one, the region between the lumen and the stent.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Axis" label="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 0">
        <Documentation>The vessel's axis; 0 0 0: the scene's (the reader's ISRAxis), else the lumen's principal axis.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Sections" label="Sections" command="SetSections" number_of_elements="1" default_values="200"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Cross-sections along the lumen.</Documentation>
      </IntVectorProperty>
      <Hints>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
