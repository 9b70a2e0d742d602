/**
 * @class   isrSettingsDialog
 * @brief   Edits the persisted settings: one field per option of vtkISRViewOptions marked as a
 *          setting, validated by the option's own parser (the command line's).
 */
#ifndef isrSettingsDialog_h
#define isrSettingsDialog_h

#include "vtkISRViewOptions.h"

#include <QDialog>

#include <map>
#include <string>

class QLabel;
class QLineEdit;

class isrSettingsDialog : public QDialog
{
  Q_OBJECT
public:
  isrSettingsDialog(const vtkISRViewOptions& options, QWidget* parent = nullptr);
  const vtkISRViewOptions& GetOptions() const { return this->Options; }
  void accept() override;

private:
  vtkISRViewOptions Options;
  std::map<std::string, QLineEdit*> Fields;
  QLabel* Problem = nullptr;
};

#endif
