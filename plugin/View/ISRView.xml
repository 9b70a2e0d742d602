<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="ISRView" class="vtkISRPVRenderView" label="ISR View"
                     base_proxygroup="views" base_proxyname="RenderView">
      <Documentation short_help="A render view with ISR ambient occlusion and the shadow projection cube.">
        ParaView's render view plus the ISR depth cues: screen-space ambient occlusion computed
        after parallel compositing (no seams between pieces), and the shadow projection cube, the
        model's orthographic shadows on three far walls of a box around the whole series.
      </Documentation>
      <IntVectorProperty name="ISRSSAO" label="Ambient Occlusion (SSAO)" command="SetISRSSAO" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Screen-space ambient occlusion.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRSSAORadius" label="SSAO Radius" command="SetISRSSAORadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e9"/>
        <Documentation>Occlusion radius in world units (0: a fraction of the scene's diagonal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ISRSSAORelativeRadius" label="SSAO Relative Radius" command="SetISRSSAORelativeRadius" number_of_elements="1"
                            default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>With a radius of 0: the radius as a fraction of the scene's diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRSSAOKernelSize" label="SSAO Kernel Size" command="SetISRSSAOKernelSize" number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="8" max="128"/>
        <Documentation>Samples per pixel.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ISRSSAOMode" label="SSAO Mode" command="SetISRSSAOMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="horizon"/>
          <Entry value="1" text="thesis"/>
        </EnumerationDomain>
        <Documentation>The estimator: horizon follows ray-traced ambient occlusion; thesis is the 2016 hemisphere test.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRSSAOResolution" label="SSAO Resolution" command="SetISRSSAOResolution" number_of_elements="1" default_values="0.75">
        <DoubleRangeDomain name="range" min="0.25" max="1"/>
        <Documentation>Resolution of the occlusion as a fraction of the view's (1: the most accurate, with blur 0).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRSSAOBlur" label="SSAO Blur" command="SetISRSSAOBlur" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="4"/>
        <Documentation>Blur: 0 off (a fine grain shows), 1 the noise tile's own filter, 2 to 4 wider (smoother, softer contact shadows).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRSSAOIntensity" label="SSAO Intensity" command="SetISRSSAOIntensity" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="4"/>
        <Documentation>Strength of the occlusion.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRShadowCube" label="Shadow Cube" command="SetISRShadowCube" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>The shadow projection cube.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRShadowCubePadding" label="Shadow Cube Padding" command="SetISRShadowCubePadding" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>Space between the model and the walls, as a fraction of the diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRShadowCubeResolution" label="Shadow Map Resolution" command="SetISRShadowCubeResolution" number_of_elements="1" default_values="1024">
        <IntRangeDomain name="range" min="64" max="4096"/>
        <Documentation>Side of each shadow map in texels.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRShadowCubeStrength" label="Shadow Strength" command="SetISRShadowCubeStrength" number_of_elements="1" default_values="0.6">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>How dark the shadows are.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ISRShadowCubeElementColors" label="Shadow Cube Element Colors" command="SetISRShadowCubeElementColors"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Each shadow in the colour of its representation (its solid colour), not grey.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ISRClipPlanes" label="Clip Planes" command="AddISRClipPlane" clean_command="RemoveAllISRClipPlanes" repeat_command="1" number_of_elements_per_command="6" number_of_elements="0" default_values="none">
        <Documentation>Clip planes, six numbers each: a point on the plane, then its normal; the side the normal points to is kept (at most 6). The shaders clip: moving a plane re-executes nothing.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ISRUnclippedElements" label="Unclipped Elements" command="AddISRUnclippedElement" clean_command="RemoveAllISRUnclippedElements" repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>Elements the clip planes leave whole, by name (e.g. stent), as isr-viewer's --unclipped: for an ISR Surface drawn from the GPU pool (ParaView's own actor clips every block alike). A name no shown scene has is reported once.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ISRClipCaps" label="Clip Caps" command="SetISRClipCaps" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fill the cut faces of the elements that bound a volume (alone or together: the wall with the lumen), in the colour of the outer one, as isr-viewer does. For an ISR Surface drawn from the GPU pool (serial and parallel); behind a filter, and for other representations, the cut stays open.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="ISR Depth Cues">
        <Property name="ISRSSAO"/>
        <Property name="ISRSSAORadius"/>
        <Property name="ISRSSAORelativeRadius"/>
        <Property name="ISRSSAOMode"/>
        <Property name="ISRSSAOResolution"/>
        <Property name="ISRSSAOKernelSize"/>
        <Property name="ISRSSAOBlur"/>
        <Property name="ISRSSAOIntensity"/>
        <Property name="ISRShadowCube"/>
        <Property name="ISRShadowCubePadding"/>
        <Property name="ISRShadowCubeResolution"/>
        <Property name="ISRShadowCubeStrength"/>
        <Property name="ISRShadowCubeElementColors"/>
      </PropertyGroup>
      <PropertyGroup label="ISR Clip Planes">
        <Property name="ISRClipPlanes"/>
        <Property name="ISRUnclippedElements"/>
        <Property name="ISRClipCaps"/>
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
