/**
 * @file   vtkISRSSAOShaders.h
 * @brief  The GLSL of vtkISRSSAOPass, one string per stage and variant.
 *
 * Positions are reconstructed from window depth with four rows of the projection (uniforms
 * `zFromDepth`, `wFromZ`, `xyFromZ`, `inverseDiagonal`, filled by the pass from the camera's
 * projection matrix): exact for parallel and perspective projections, including off-axis ones,
 * at a few operations a sample instead of a 4x4 product and a division.
 *
 * The occlusion stage writes (occlusion, view-space z) to a two-channel float target; z >= 0
 * means "no surface here" (every visible surface has z < 0 in VTK's view space), so the blur
 * needs one fetch a tap for both its value and its edge weight.
 */
#ifndef vtkISRSSAOShaders_h
#define vtkISRSSAOShaders_h

namespace vtkISRSSAOShaders
{
/// Uniforms and position reconstruction shared by the occlusion shaders.
extern const char* const Reconstruction;
///@{
/// fetchNormal(uv, depth): the G-buffer's normal, or one reconstructed from depth differences.
extern const char* const GBufferNormal;
extern const char* const DepthNormal;
///@}
///@{
/// The thesis's hemisphere estimator (KERNEL_SIZE samples).
extern const char* const HemisphereDeclarations;
extern const char* const HemisphereImplementation;
///@}
///@{
/// The horizon estimator (SLICES slices, STEPS steps a side).
extern const char* const HorizonDeclarations;
extern const char* const HorizonImplementation;
///@}
///@{
/// One direction of the separable blur (ISR_BLUR_BILATERAL, ISR_BLUR_NORMALS select variants).
extern const char* const BlurDeclarations;
extern const char* const BlurImplementation;
///@}
///@{
/// The colour times the occlusion, replacing the target.
extern const char* const CompositeDeclarations;
extern const char* const CompositeImplementation;
///@}
}

#endif
