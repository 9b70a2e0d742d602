/**
 * @class   vtkISRElementMaterials
 * @brief   The scene's element colours as the default block colours of a view's geometry
 *          representations (the ISR scene reader puts them in each block's field data).
 *
 * ParaView 5.11 has no way for data to suggest a block's colour: every block starts white.
 * Before each render (Apply(), from the renderer's StartEvent) a block whose field data holds
 * ISRElementColor gets that colour on its representation's mappers unless a colour was chosen
 * for it or for a block above it (the user's choice wins: ParaView re-applies its BlockColors
 * when the data changes and this only fills what is left). Block colours hide scalar colouring
 * in VTK's composite mapper, so the defaults are taken off while a representation colours by
 * an array. Specular (one per actor in VTK) is set once per representation, from its blocks'
 * ISRElementSpecular; a later change in the GUI wins.
 */
#ifndef vtkISRElementMaterials_h
#define vtkISRElementMaterials_h

#include <array>
#include <map>
#include <set>

class vtkCompositeDataDisplayAttributes;
class vtkDataObject;
class vtkMapper;
class vtkView;

class vtkISRElementMaterials
{
public:
  /// Fills in the default colours of every geometry representation of `view`.
  void Apply(vtkView* view);

private:
  using Colors = std::map<vtkDataObject*, std::array<double, 3>>;
  void ApplyToMapper(
    vtkMapper* mapper, bool scalarColoring, std::map<vtkCompositeDataDisplayAttributes*, Colors>& set);
  void Visit(vtkDataObject* block, vtkCompositeDataDisplayAttributes* attributes, bool chosenAbove,
    bool scalarColoring, const Colors& before, Colors& now);

  /// The colours set here (to tell them from the user's), per mapper's display attributes, for
  /// the blocks of the last render only.
  std::map<vtkCompositeDataDisplayAttributes*, Colors> Set;
  std::set<const void*> SpecularDone; ///< representations whose specular was set
};

#endif
