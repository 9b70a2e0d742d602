<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="ISRSurfaceRepresentation" class="vtkISRPlaybackRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations" base_proxyname="SurfaceRepresentation">
      <Documentation short_help="A surface of an ISR scene drawn from time steps resident on the GPU.">
        ParaView's Surface representation of an ISR scene reader's output, drawn through the GPU
        pool of isr-viewer: the current time step and its prefetched neighbours stay on the GPU,
        so playing the series costs little more than a still frame. Everything else (colouring,
        block colours and visibilities, selection) is the Surface representation's.
      </Documentation>
      <DoubleVectorProperty name="ISRUploadBudgetMB" label="Upload Budget (MB)" command="SetUploadBudgetMB"
                            number_of_elements="1" default_values="64" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="4096"/>
        <Documentation>The most the GPU pool uploads in one frame.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ISRUploadFraction" label="Upload Share of a Frame" command="SetUploadFraction"
                            number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The share of a frame's time the uploads may add (0: the budget is the cap).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRPoolDrawing" label="Drawn From GPU-Resident Steps" command="GetPoolDrawing"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>1 when the last frame was drawn by the GPU pool (else ParaView's own actor drew
          it: a filter in between, rendering on the client, a parallel frame on one rank).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ISRPoolBufferBuilds" label="GPU Pool Buffer Builds" command="GetPoolBufferBuilds"
                         information_only="1" panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>Buffer builds of the GPU pool so far: showing resident steps adds none.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds "ISR Surface" to the representation types.</Documentation>
      <RepresentationType subproxy="ISRSurfaceRepresentation" text="ISR Surface" subtype="Surface"/>
      <SubProxy>
        <Proxy name="ISRSurfaceRepresentation" proxygroup="representations" proxyname="ISRSurfaceRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <Property name="ISRUploadBudgetMB"/>
          <Property name="ISRUploadFraction"/>
          <Property name="ISRPoolDrawing"/>
          <Property name="ISRPoolBufferBuilds"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
