#include "isrHelp.h"

#include "vtkVersion.h"

#include <QDesktopServices>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QUrl>

QString isrHelp::ControlsText()
{
  return QObject::tr(
    "<h3>Mouse</h3>"
    "<table>"
    "<tr><td>Left drag</td><td>rotate about the look-at point</td></tr>"
    "<tr><td>Middle drag</td><td>grab the surface (the point under the cursor stays under it)</td></tr>"
    "<tr><td>Wheel, right drag</td><td>zoom toward the cursor</td></tr>"
    "</table>"
    "<h3>Touch</h3>"
    "<table>"
    "<tr><td>One finger</td><td>rotate</td></tr>"
    "<tr><td>Hold half a second, then drag</td><td>grab</td></tr>"
    "<tr><td>Pinch</td><td>zoom about the fingers' centre</td></tr>"
    "</table>"
    "<h3>Keyboard</h3>"
    "<table>"
    "<tr><td>Space</td><td>play or pause</td></tr>"
    "<tr><td>Left, Right</td><td>one time step back or forward</td></tr>"
    "<tr><td>Home, End</td><td>first or last time step</td></tr>"
    "<tr><td>R</td><td>reset the view</td></tr>"
    "<tr><td>X, Y, Z (Shift: the other way)</td><td>look along an axis</td></tr>"
    "<tr><td>Ctrl+O, Ctrl+P, Ctrl+E, Ctrl+Q</td><td>open, save a screenshot, export an animation, "
    "quit</td></tr>"
    "<tr><td>F5</td><td>reload the scene file (File &gt; Follow the Scene File: whenever it changes)</td></tr>"
    "<tr><td>Ctrl+K</td><td>the clip planes (View &gt; Clip Planes)</td></tr>"
    "</table>"
    "<h3>Cutoff slider (click it first)</h3>"
    "<table>"
    "<tr><td>Left, Right (Shift: faster)</td><td>move the selected handle</td></tr>"
    "<tr><td>Home, End</td><td>move it to an end</td></tr>"
    "<tr><td>Down, Up</td><td>select the low or the high handle</td></tr>"
    "<tr><td>Shown fields</td><td>type the lowest and highest value shown, then Enter</td></tr>"
    "</table>");
}

QString isrHelp::AboutText()
{
  return QObject::tr("<h3>ISR Viewer %1</h3>"
                     "<p>Real-time visualization of in-stent restenosis simulations.</p>"
                     "<p>VTK %2, Qt %3</p>")
    .arg(QStringLiteral(ISR_VERSION))
    .arg(QString::fromLatin1(vtkVersion::GetVTKVersion()))
    .arg(QString::fromLatin1(qVersion()));
}

QString isrHelp::DocumentationPath()
{
  const QString readme = QStringLiteral(ISR_DOCUMENTATION_DIR "/README.md");
  return QFileInfo::exists(readme) ? readme : QString();
}

void isrHelp::AddTo(QMenu* menu, QWidget* parent)
{
  menu->addAction(QObject::tr("&Controls"), parent,
    [parent] { QMessageBox::information(parent, QObject::tr("Controls"), ControlsText()); });
  menu->addAction(QObject::tr("&Documentation"), parent,
    [parent]
    {
      const QString path = DocumentationPath();
      if (path.isEmpty() || !QDesktopServices::openUrl(QUrl::fromLocalFile(path)))
        QMessageBox::information(parent, QObject::tr("Documentation"),
          path.isEmpty()
            ? QObject::tr("The documentation (README.md and docs/) comes with the sources.")
            : QObject::tr("The documentation is at %1 and in the docs folder beside it.").arg(path));
    });
  menu->addSeparator();
  menu->addAction(QObject::tr("&About ISR Viewer"), parent,
    [parent] { QMessageBox::about(parent, QObject::tr("About ISR Viewer"), AboutText()); });
}
