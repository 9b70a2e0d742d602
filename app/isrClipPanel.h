/**
 * @class   isrClipPanel
 * @brief   View > Clip Planes: the scene view's clip planes as a list to edit, and a handle in the
 *          view to drag and turn the selected one.
 *
 * Add puts a plane through the middle of the series bounds facing away from the camera, so it
 * cuts away the half of the model nearest the viewer; the fields set the selected plane's origin
 * and normal exactly; the slider moves it along its normal across the model; the handle (VTK's
 * implicit plane widget) drags its origin and turns its normal in the view. Every change goes to
 * vtkISRSceneView::SetClipPlanes at once: one frame, no upload. The element list chooses which
 * elements the planes cut (an unchecked one stays whole). Refresh() shows the view's planes
 * again (after a scene is opened). The panel never holds planes the view refused.
 */
#ifndef isrClipPanel_h
#define isrClipPanel_h

#include "vtkISRClipPlane.h"
#include "vtkNew.h"

#include <QWidget>

#include <array>
#include <functional>

class QCheckBox;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;
class vtkCallbackCommand;
class vtkImplicitPlaneWidget2;
class vtkISRSceneView;
class vtkRenderWindowInteractor;

class isrClipPanel : public QWidget
{
  Q_OBJECT
public:
  isrClipPanel(vtkISRSceneView* view, std::function<void()> render, QWidget* parent = nullptr);
  ~isrClipPanel() override;

  /// The interactor the handle works in (the window's).
  void SetInteractor(vtkRenderWindowInteractor* interactor);
  /// Shows the view's planes and caps again, the first plane selected.
  void Refresh();
  /// The plane the fields, the slider and the handle edit (-1: none).
  int GetSelected() const;

  /// Adds a plane through the middle of the model facing away from the camera; selects it.
  void AddPlane();
  void RemoveSelected();

private:
  void BuildFields();
  /// The selected plane's origin and normal into the fields, the slider and the handle.
  void ShowSelected();
  /// Sets the planes on the view (which may refuse: the panel then shows the view's again).
  void Commit(const std::vector<vtkISRClipPlane>& planes);
  void FieldsChanged();
  void SliderMoved(int value);
  void HandleMoved();
  void PlaceHandle();
  std::array<double, 6> Bounds() const;

  vtkISRSceneView* View;
  std::function<void()> Render;
  QListWidget* List = nullptr;
  QListWidget* Elements = nullptr; ///< checked: the planes cut the element
  QPushButton* Remove = nullptr;
  std::array<QLineEdit*, 6> Fields{}; ///< origin x, y, z, normal x, y, z (any finite number)
  QSlider* Offset = nullptr;
  QCheckBox* Caps = nullptr;
  QCheckBox* Handle = nullptr;
  bool Showing = false; ///< while the panel itself writes its widgets
  vtkNew<vtkImplicitPlaneWidget2> Widget;
  vtkNew<vtkCallbackCommand> WidgetObserver;
};

#endif
