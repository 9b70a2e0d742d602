/**
 * @class   isrExportDialog
 * @brief   File > Export Animation: where the frames go and which, at what rate, size and turn.
 *
 * The output's kind follows its name, as on the command line: .mp4, .avi or .ogv is a movie;
 * .png or .jpg an image series (a name without a frame number field gets "_%04d" before its
 * extension). The dialog refuses to close on what the export would refuse (vtkISRFrameOutput's
 * checks, the time step range) and says why beside the buttons, so the export itself starts only
 * with settings that can be written.
 */
#ifndef isrExportDialog_h
#define isrExportDialog_h

#include "vtkISRAnimationPlan.h"
#include "vtkISRFrameOutput.h"

#include <QDialog>
#include <QString>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

class isrExportDialog : public QDialog
{
  Q_OBJECT
public:
  struct Request
  {
    QString Path;
    vtkISRAnimationPlan::Range Range;
    int FramesPerSecond = 10;
    double Orbit = 0.0;
    int Width = 1280;
    int Height = 720;
    bool Transparent = false;
  };

  /// `indices` and `labels`: the scene's time step indices and how the timeline names them.
  isrExportDialog(const Request& initial, const std::vector<long long>& indices, const QStringList& labels,
    QWidget* parent = nullptr);
  Request GetRequest() const;
  /// "" when the request can be exported, else why not.
  static QString Check(const Request& request, const std::vector<long long>& indices);
  /// The output the request asks for (a movie or a series, by the name's extension).
  static vtkISRFrameOutput::Settings OutputSettings(const Request& request);
  /// A series name gets a frame number field when it has none ("a.png" -> "a_%04d.png").
  static QString WithFrameField(const QString& path);
  void accept() override;

private:
  void Browse();

  std::vector<long long> Indices;
  QLineEdit* PathEdit = nullptr;
  QComboBox* FirstBox = nullptr;
  QComboBox* LastBox = nullptr;
  QSpinBox* StrideBox = nullptr;
  QSpinBox* RateBox = nullptr;
  QDoubleSpinBox* OrbitBox = nullptr;
  QSpinBox* WidthBox = nullptr;
  QSpinBox* HeightBox = nullptr;
  QCheckBox* TransparentBox = nullptr;
  QLabel* Problem = nullptr;
};

#endif
