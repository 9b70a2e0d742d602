/**
 * @brief   isr-viewer's Help menu: the controls, where the documentation is, the versions.
 *
 * Texts apart from the widgets, so that the tests read what the user reads.
 */
#ifndef isrHelp_h
#define isrHelp_h

#include <QString>

class QMenu;
class QWidget;

namespace isrHelp
{
/// Mouse, touch and keyboard controls, as rich text.
QString ControlsText();
/// ISR Viewer's, VTK's and Qt's versions, as rich text.
QString AboutText();
/// The README this build came with (empty when it is not on this machine).
QString DocumentationPath();
/// Adds Controls, Documentation and About entries to `menu`; dialogs open over `parent`.
void AddTo(QMenu* menu, QWidget* parent);
}

#endif
