/**
 * @file   vtkISRSSAOShaders.h
 * @brief  The GLSL of vtkISRSSAOPass, one string per stage and variant.
 *
 * Positions are reconstructed from window depth with four rows of the projection (uniforms
 * `zFromDepth`, `wFromZ`, `xyFromZ`, `inverseDiagonal`, filled by the pass from the camera's
 * projection matrix): exact for parallel and perspective projections, including off-axis ones
 * (a window centre), at a few operations a sample instead of a 4x4 product and a division. The
 * blur's edge slopes assume no view shear (vtkCamera::SetViewShear), which nothing here sets.
 *
 * The occlusion stage writes (occlusion, edge key, its slopes along x and y) to a float RGBA
 * target: the key is -1/z (perspective) or z (parallel), affine in screen space on a plane, and
 * NO_SURFACE (3e38) where there is no surface, so the blur needs one fetch a tap for both its
 * value and its edge weight.
 */
#ifndef vtkISRSSAOShaders_h
#define vtkISRSSAOShaders_h

namespace vtkISRSSAOShaders
{
/// What a fragment writes to the G-buffer's normal target where it has no normal (a cap): black
/// with alpha 1, which blending keeps exact and no encoded unit normal equals.
extern const char* const NoNormal;
/// NO_SURFACE, which the occlusion stage writes and the blur tests, and hasNormal(encoded), the
/// test for NoNormal and cleared texels: put before either.
extern const char* const EdgeKeyConstants;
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
/// One direction of the separable blur (ISR_BLUR_BILATERAL: cross-bilateral, else plain).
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
