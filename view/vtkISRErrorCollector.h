/**
 * @class   vtkISRErrorCollector
 * @brief   Collects the messages of VTK error events instead of letting them reach the output
 *          window, so a front end can show them (a dialog, a status line, an exit message).
 *
 * Readers report a file they cannot read with vtkErrorMacro, which names the file; the message
 * kept is that text without VTK's "ERROR: In file, line" preamble, once per distinct message. The
 * executive's echo of a failed request ("returned failure for request") adds nothing and is
 * dropped.
 */
#ifndef vtkISRErrorCollector_h
#define vtkISRErrorCollector_h

#include "vtkISRViewModule.h"
#include "vtkNew.h"

#include <string>
#include <utility>
#include <vector>

class vtkCallbackCommand;
class vtkObject;

class VTKISRVIEW_EXPORT vtkISRErrorCollector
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

private:
  vtkNew<vtkCallbackCommand> Observer;
  std::vector<std::pair<vtkObject*, unsigned long>> Observed;
  std::vector<std::string> Messages;
};

#endif
