/**
 * @class   vtkISRErrorCollector
 * @brief   Collects the messages of VTK error events instead of letting them reach the output
 *          window, so a front end can show them (a dialog, a status line, an exit message).
 *
 * Readers report a file they cannot read with vtkErrorMacro, which names the file; the message
 * kept is that text without VTK's "ERROR: In file, line" preamble, once per distinct message. The
 * executive's echo of a failed request ("returned failure for request") adds nothing and is
 * dropped.
 *
 * Errors of objects nobody observes (the XML parser inside a reader, which says why a file is
 * not well-formed) go to VTK's output window and logger, which print several lines with colour
 * codes. CaptureThread sends what VTK's output window receives on the calling thread to a
 * collector for its lifetime, so the cause reaches the message naming the file (readers run on
 * several threads at once in `isr convert`: each thread captures its own). RouteOutputWindow()
 * installs the window that does this, once per process, and turns VTK's logger off on stderr;
 * messages no thread captures are printed as one line each.
 */
#ifndef vtkISRErrorCollector_h
#define vtkISRErrorCollector_h

#include "vtkISRCoreModule.h"
#include "vtkNew.h"

#include <string>
#include <utility>
#include <vector>

class vtkCallbackCommand;
class vtkObject;

class VTKISRCORE_EXPORT vtkISRErrorCollector
{
public:
  vtkISRErrorCollector();
  ~vtkISRErrorCollector();
  vtkISRErrorCollector(const vtkISRErrorCollector&) = delete;
  vtkISRErrorCollector& operator=(const vtkISRErrorCollector&) = delete;

  /// Collects the error events of `object` (for an algorithm, observe its executive too).
  void Observe(vtkObject* object);
  /// Stops collecting from every observed object.
  void ForgetAll();

  const std::vector<std::string>& GetMessages() const { return this->Messages; }
  void Add(const std::string& message);
  void Clear() { this->Messages.clear(); }
  bool Empty() const { return this->Messages.empty(); }
  /// The messages, one per line.
  std::string Joined() const;

  /// The text of an error event without its preamble and trailing white space.
  static std::string MessageOf(const char* text);

  /// While it lives, VTK's output window text on this thread goes to `collector` (errors and
  /// warnings), after RouteOutputWindow().
  class VTKISRCORE_EXPORT CaptureThread
  {
  public:
    explicit CaptureThread(vtkISRErrorCollector& collector);
    ~CaptureThread();
    CaptureThread(const CaptureThread&) = delete;
    CaptureThread& operator=(const CaptureThread&) = delete;

  private:
    vtkISRErrorCollector* Previous;
  };

  /// Installs the routing output window (idempotent) and silences VTK's logger on stderr: for
  /// command-line tools, whose own messages name the file.
  static void RouteOutputWindow();

private:
  vtkNew<vtkCallbackCommand> Observer;
  std::vector<std::pair<vtkObject*, unsigned long>> Observed;
  std::vector<std::string> Messages;
};

#endif
