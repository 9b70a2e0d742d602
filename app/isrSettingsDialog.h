/**
 * @class   isrSettingsDialog
 * @brief   Edits the persisted settings: one typed widget per option of the schema marked as a
 *          setting (a check box for booleans, spin boxes with the schema's range and unit for
 *          numbers, the help as tooltip), each value set through the option's own parser.
 */
#ifndef isrSettingsDialog_h
#define isrSettingsDialog_h

#include "vtkISRViewOptions.h"

#include <QDialog>

#include <functional>
#include <map>
#include <string>

class QLabel;
class QWidget;

class isrSettingsDialog : public QDialog
{
  Q_OBJECT
public:
  isrSettingsDialog(const vtkISRViewOptions& options, QWidget* parent = nullptr);
  const vtkISRViewOptions& GetOptions() const { return this->Options; }
  /// The widget editing option `name` (tests), or null.
  QWidget* GetField(const std::string& name) const;
  void accept() override;

private:
  struct Field
  {
    QWidget* Widget;
    std::function<std::string()> Text; ///< the value as the option's parser reads it
  };
  Field MakeField(const vtkISRViewOptions::Option& option);

  vtkISRViewOptions Options;
  std::map<std::string, Field> Fields;
  QLabel* Problem = nullptr;
};

#endif
