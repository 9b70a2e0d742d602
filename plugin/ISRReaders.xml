<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ISRSceneReaderProxy: vtkSMISRSceneReaderProxy, a source proxy that titles scalar bars
         with the scene's units. -->
    <ISRSceneReaderProxy name="ISRSceneReader" class="vtkISRSceneReader" label="ISR Scene Reader">
      <Documentation short_help="Reads an ISR scene (.isr) through a prefetching cache."
                     long_help="Time steps of an in-stent restenosis scene: elements (stent, vessel layers, neointima) in variants, with per-vertex attributes.">
        The ISR scene reader streams the time steps of a scene from a memory-budgeted cache that
        reads the neighbouring steps ahead in the playing direction. Each element is a block of the
        output (a multiblock data set, or a partitioned dataset collection with Multi Block Output
        off); the attributes are point arrays.
      </Documentation>
      <StringVectorProperty name="FileName" label="File Name" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The scene file (.isr).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The physical times of the scene's time steps.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="VariantNames" command="GetVariantNames" information_only="1">
        <StringArrayHelper/>
      </StringVectorProperty>
      <StringVectorProperty name="AttributeUnits" command="GetAttributeUnits" information_only="1">
        <StringArrayHelper/>
        <Documentation>The attributes' units, as name, unit pairs (scalar bar titles).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TimeLabelAnnotation" command="GetTimeLabel" information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>"Time (UNIT)" with the scene's time unit: ParaView's time label.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Variant" label="Variant" command="SetVariant" number_of_elements="1" default_values="">
        <StringListDomain name="list">
          <RequiredProperties>
            <Property name="VariantNames" function="ArrayList"/>
          </RequiredProperties>
        </StringListDomain>
        <Documentation>The variant to show (for example the full or the clipped vessel).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ElementInfo" command="GetElementSelection" number_of_elements_per_command="2"
                            information_only="1" si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="Elements" label="Elements" command="GetElementSelection" information_property="ElementInfo"
                            number_of_elements_per_command="2" element_types="2 0" repeat_command="1"
                            si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="ElementInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The elements to read (hidden elements are not read at all).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AttributeInfo" command="GetAttributeSelection" number_of_elements_per_command="2"
                            information_only="1" si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="Attributes" label="Attributes" command="GetAttributeSelection" information_property="AttributeInfo"
                            number_of_elements_per_command="2" element_types="2 0" repeat_command="1"
                            si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="AttributeInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The per-vertex attributes to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseProxies" label="Use Proxies" command="SetUseProxies" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Read the scene's low-polygon proxies instead of the full meshes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CacheBudgetMB" label="Cache Budget (MB)" command="SetCacheBudgetMB" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e7"/>
        <Documentation>Memory for cached time steps in MB (0: a quarter of the memory).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ReportSeriesRanges" label="Report Series Ranges" command="SetReportSeriesRanges" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Attribute ranges are the scene's whole-series ranges (so colour maps keep their
          meaning from step to step); off: each time step's own ranges.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeArrayRanges" label="Compute Array Ranges" command="SetComputeArrayRanges" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Find the arrays' ranges while the cache loads them, so that ParaView's data
          information does not scan every array on every time step.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MultiBlockOutput" label="Multi-Block Output" command="SetMultiBlockOutput" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Deliver a multiblock data set (one block per element) instead of a partitioned
          dataset collection: ParaView's geometry filter copies every partitioned dataset it renders
          on every time step, and passes multiblock blocks through.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Prefetch" label="Prefetch" command="SetPrefetch" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Read the neighbouring time steps ahead, in the playing direction.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PrefetchWindow" label="Prefetch Window" command="SetPrefetchWindow" number_of_elements="1"
                         default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>How many time steps to read ahead.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IOThreads" label="IO Threads" command="SetIOThreads" number_of_elements="1" default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Threads reading files.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="isr" file_description="ISR Scene Files"/>
        <!-- Drawn from GPU-resident time steps by default (vtkISRPlaybackRepresentation). -->
        <RepresentationType view="RenderView" type="ISR Surface"/>
        <RepresentationType view="ISRView" type="ISR Surface"/>
      </Hints>
    </ISRSceneReaderProxy>

    <SourceProxy name="ISRBinReader" class="vtkISRBinReader" label="ISR BIN Reader">
      <Documentation short_help="Reads one ISR BIN mesh or agents file and its attribute files."
                     long_help="One mesh or agents file of the ISR BIN format (docs/bin-format.md) with the attribute files next to it.">
        Positions, normals, triangles and per-vertex attributes, used in place from a memory map. Agents (BIN version 2):
        the centres as points with a vertex cell each, their radii as the point array radius (the Point Gaussian
        representation scaled by radius draws them as spheres), and the agents' attributes.
      </Documentation>
      <StringVectorProperty name="FileName" label="File Name" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh or agents file (.bin).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AttributeInfo" command="GetAttributeSelection" number_of_elements_per_command="2"
                            information_only="1" si_class="vtkSIDataArraySelectionProperty"/>
      <StringVectorProperty name="Attributes" label="Attributes" command="GetAttributeSelection" information_property="AttributeInfo"
                            number_of_elements_per_command="2" element_types="2 0" repeat_command="1"
                            si_class="vtkSIDataArraySelectionProperty">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property function="ArrayList" name="AttributeInfo"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The attribute files (mesh.NAME.bin) to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="UseMemoryMap" label="Use Memory Map" command="SetUseMemoryMap" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Map the file instead of reading it into memory (zero-copy). Off by default: a mapped file that another program truncates or rewrites loses its data (it then reads as zeros, with an error naming the file, until read again).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="bin" file_description="ISR BIN Files (meshes, agents)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
