/**
 * @class   isrMainWindow
 * @brief   The isr-viewer window: UI wiring around a vtkISRSceneView, nothing else.
 *
 * Timeline at the bottom (first, back, play/pause, forward, last, slider, speed, physical time),
 * scene panel on the right (variant, elements with visibility and colour-mapping check boxes,
 * attribute, colormap, scale, range mode, the cutoff slider, SSAO and shadow cube), a frame-time
 * overlay in the render area. Settings come from the shared option table (vtkISRViewOptions) and
 * persist with QSettings under the options' command-line names.
 */
#ifndef isrMainWindow_h
#define isrMainWindow_h

#include "isrExportDialog.h"
#include "vtkISRFrameTimes.h"
#include "vtkISRGPUFrameTimes.h"
#include "vtkISRSceneView.h"
#include "vtkISRViewOptions.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QDateTime>
#include <QMainWindow>
#include <QStringList>

#include <vector>

class QAction;
class QDockWidget;
class QKeySequence;
class QFileSystemWatcher;
class isrClipPanel;
class isrHistoryPanel;
class isrQuantitiesPanel;
class vtkActor;
class vtkCommand;
class QCheckBox;
class QGroupBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QMenu;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;
class QVTKOpenGLNativeWidget;
class isrRangeSlider;
class isrTouchNavigation;
class vtkGenericOpenGLRenderWindow;
class vtkISRInteractorStyle;
class vtkRenderer;
class vtkTextActor;

class isrMainWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit isrMainWindow(const vtkISRViewOptions& options, QWidget* parent = nullptr);
  ~isrMainWindow() override;

  /// Opens a scene (empty: the built-in demo). On failure shows an error dialog (when
  /// `showErrors`) and keeps the previous scene; returns false.
  bool OpenScene(const QString& path, bool showErrors = true);
  QString LastError() const { return this->Error; }

  void SetTimeStep(int timeStep);
  void Render();

  ///@{
  /// For tests and scripting: the parts the window wires together.
  vtkISRSceneView* GetSceneView() const { return this->SceneView; }
  vtkRenderer* GetRenderer() const { return this->Renderer; }
  isrClipPanel* GetClipPanel() const { return this->ClipPanel; }
  vtkISRInteractorStyle* GetStyle() const { return this->Style; }
  QVTKOpenGLNativeWidget* GetRenderWidget() const { return this->RenderWidget; }
  QSlider* GetTimeSlider() const { return this->TimeSlider; }
  QComboBox* GetVariantBox() const { return this->VariantBox; }
  QComboBox* GetAttributeBox() const { return this->AttributeBox; }
  QTreeWidget* GetElementList() const { return this->ElementList; }
  QCheckBox* GetSSAOBox() const { return this->SSAOBox; }
  QCheckBox* GetShadowCubeBox() const { return this->ShadowCubeBox; }
  QLabel* GetProbeStatus() const { return this->ProbeStatus; }
  QAction* GetProbeLabelAction() const { return this->ProbeLabelAction; }
  vtkTextActor* GetProbeLabel() const { return this->ProbeLabel; }
  isrRangeSlider* GetCutoffSlider() const { return this->CutoffSlider; }
  QLineEdit* GetCutoffLowEdit() const { return this->CutoffLowEdit; }
  QLineEdit* GetCutoffHighEdit() const { return this->CutoffHighEdit; }
  const vtkISRFrameTimes& GetFrameTimes() const { return this->FrameTimes; }
  const vtkISRGPUFrameTimes& GetGPUFrameTimes() const { return this->GPUTimes; }
  ///@}

public slots:
  void OpenDialog();
  /// Reads the scene file again, the view kept (vtkISRSceneView::Reload); `following`: the newest
  /// step when the last was shown, errors on the status bar instead of a message box.
  bool ReloadScene(bool following = false);
  /// Reload whenever the scene file changes (--follow).
  void SetFollow(bool on);
  void SaveScreenshot(const QString& path = QString());
  void ShowExportDialog();
  /// Exports `request` (isrMainWindowExport.cxx) with a progress dialog; returns "" when written,
  /// "cancelled" when cancelled (nothing is left under the name), else the error, also shown.
  QString ExportAnimation(const isrExportDialog::Request& request);
  void TogglePlay();
  void StepBy(int delta);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  // isrMainWindow.cxx: window, menus, timeline, rendering.
  void BuildMenus();
  /// View > Time Label, Title... and Legend (isrMainWindowExport.cxx): what saved figures carry.
  void AddAnnotationActions(QMenu* view);
  void AddReloadActions(QMenu* file);
  void RememberSceneFile();
  void ReloadIfChanged();
  QWidget* BuildTimeline();
  void LoadSettings();
  void SaveSettings();
  void UpdateRecentMenu();
  void AddRecent(const QString& path);
  void UpdateTimeLabel();
  QString TimeLabelText(int step) const;
  void FitTimeLabel();
  void OnRenderStart();
  void OnRenderEnd();
  void ApplyResidencySettings();
  void ShowSettingsDialog();
  // isrMainWindowProbe.cxx: the probe under the cursor.
  void SetUpProbe(QMenu* view);
  void UpdateProbe();
  void ProbeAfterFrame();
  void SetUpPins(QMenu* view);
  void RemoveProbeObservers();
  void SetUpQuantities(QMenu* view);
  /// A panel in a dock at the right, hidden, shown and hidden by its View menu action (returned).
  QAction* AddPanelDock(QMenu* view, QDockWidget* dock, QWidget* panel, const QKeySequence& shortcut);
  /// The scene, cache, variant, attribute and time to the history and quantities panels.
  void UpdateAnalysisSources();
  void UpdatePinMarkers();

public:
  /// Pins the point under the display pixel (x, y) (Ctrl+click): false over the background and
  /// over a pin's marker (that point is pinned).
  bool PinAt(int x, int y);
  /// The probe at a display pixel; over a pin's marker (which hides the surface there) the pinned
  /// point's, with `pin` its index (else -1).
  vtkISRSceneView::ProbeResult ProbeAt(int x, int y, int& pin);
  isrHistoryPanel* GetHistoryPanel() const { return this->History; }
  isrQuantitiesPanel* GetQuantitiesPanel() const { return this->Quantities; }
  const std::vector<vtkSmartPointer<vtkActor>>& GetPinMarkers() const { return this->PinMarkers; }

private:
  // isrMainWindowPanels.cxx: the scene panel and its wiring.
  QWidget* BuildScenePanel();
  QGroupBox* BuildSceneGroup(QWidget* parent);
  QGroupBox* BuildColourGroup(QWidget* parent);
  QGroupBox* BuildDepthCueGroup(QWidget* parent);
  void PopulateScenePanel();
  void ApplyColoring();
  void UpdateCutoffSlider();
  /// The slider's cutoff to the view (none when it spans the range), the fields and a frame.
  void ApplySliderCutoff();
  /// The two cutoff fields (C-locale numbers, any magnitude) to the slider and the view.
  void ApplyCutoffFields();
  void ShowCutoffInFields();
  void OnElementChanged(QTreeWidgetItem* item, int column);
  /// The element list's opacity slider of `element` (object name "opacity:NAME").
  QSlider* MakeOpacitySlider(int element);

  vtkISRViewOptions Options;
  QString Error;
  QString RangeNote; ///< the colour range's note last shown in the status bar
  bool Populating = false;

  QVTKOpenGLNativeWidget* RenderWidget = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> SceneView;
  vtkNew<vtkISRInteractorStyle> Style;
  vtkNew<vtkTextActor> Overlay;
  isrTouchNavigation* Touch = nullptr;
  vtkISRFrameTimes FrameTimes;
  vtkISRGPUFrameTimes GPUTimes; ///< detached in the destructor, while the window is alive
  double RenderStartSeconds = 0.0;

  QSlider* TimeSlider = nullptr;
  QToolButton* PlayButton = nullptr;
  QDoubleSpinBox* SpeedBox = nullptr;
  QLabel* TimeLabel = nullptr;
  // isrMainWindowProbe.cxx: the probe under the cursor.
  QLabel* ProbeStatus = nullptr; ///< the status bar's probe text
  QTimer* ProbeTimer = nullptr;
  QAction* ProbeLabelAction = nullptr; ///< View > Probe Label
  vtkNew<vtkTextActor> ProbeLabel;
  int ProbeX = 0, ProbeY = 0; ///< the cursor in display pixels
  bool ProbeInside = false;   ///< the cursor is over the view
  int ProbeRetries = 0;       ///< pending probes asked again since the last move
  std::vector<unsigned long> ProbeObservers;
  isrHistoryPanel* History = nullptr;       ///< View > Point History
  isrQuantitiesPanel* Quantities = nullptr; ///< View > Quantities
  vtkSmartPointer<vtkCommand> PinCommand;
  std::vector<vtkSmartPointer<vtkActor>> PinMarkers;
  double PinMarkerRadius = 0.0;
  QTimer* PlayTimer = nullptr;
  QTimer* UploadTimer = nullptr; ///< one more frame for the GPU pool's uploads
  QTimer* UploadPoll = nullptr;  ///< looks for prefetched data while the window is idle
  QTimer* IdleTrim =
    nullptr; ///< after two seconds without a frame: the heap's free memory back (vtkISRHeapPolicy)
  QMenu* RecentMenu = nullptr;
  QAction* OverlayAction = nullptr;
  isrClipPanel* ClipPanel = nullptr; ///< View > Clip Planes
  // isrMainWindowReload.cxx: File > Reload, File > Follow the Scene File.
  QAction* FollowAction = nullptr;
  QFileSystemWatcher* Watcher = nullptr;
  QTimer* ReloadTimer = nullptr;
  QDateTime WatchedTime, WatchedInode; ///< the scene file as last read (modified, changed)
  qint64 WatchedSize = -1;
  QStringList Recent;

  QComboBox* VariantBox = nullptr;
  QTreeWidget* ElementList = nullptr;
  QComboBox* AttributeBox = nullptr;
  QComboBox* ColorMapBox = nullptr;
  QComboBox* ScaleBox = nullptr;
  QComboBox* RangeModeBox = nullptr;
  QDoubleSpinBox* ManualLow = nullptr;
  QDoubleSpinBox* ManualHigh = nullptr;
  isrRangeSlider* CutoffSlider = nullptr;
  QLineEdit* CutoffLowEdit = nullptr;
  QLineEdit* CutoffHighEdit = nullptr;
  QLabel* CutoffUnit = nullptr;
  QCheckBox* SSAOBox = nullptr;
  QDoubleSpinBox* SSAOIntensity = nullptr;
  QSpinBox* SSAOKernel = nullptr;
  QComboBox* SSAOMode = nullptr;
  QCheckBox* ShadowCubeBox = nullptr;
  QDoubleSpinBox* ShadowStrength = nullptr;
  QCheckBox* ShadowColorsBox = nullptr;
};

#endif
