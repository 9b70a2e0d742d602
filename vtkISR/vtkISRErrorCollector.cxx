#include "vtkISRErrorCollector.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkLogger.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <mutex>

namespace
{
thread_local vtkISRErrorCollector* CurrentCapture = nullptr;

/// VTK's output window for the tools: text goes to the calling thread's capture, else to stderr
/// as one line without VTK's preamble.
class vtkISRRoutingOutputWindow : public vtkOutputWindow
{
public:
  static vtkISRRoutingOutputWindow* New();
  vtkTypeMacro(vtkISRRoutingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    const std::string message = vtkISRErrorCollector::MessageOf(text);
    if (message.empty())
      return;
    if (CurrentCapture)
      CurrentCapture->Add(message);
    else if (message.find("returned failure for request") == std::string::npos)
    {
      static std::mutex mutex;
      std::lock_guard<std::mutex> lock(mutex);
      std::cerr << "VTK: " << message << "\n";
    }
  }
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(vtkISRRoutingOutputWindow);
}

vtkISRErrorCollector::CaptureThread::CaptureThread(vtkISRErrorCollector& collector)
  : Previous(CurrentCapture)
{
  CurrentCapture = &collector;
}

vtkISRErrorCollector::CaptureThread::~CaptureThread()
{
  CurrentCapture = this->Previous;
}

void vtkISRErrorCollector::RouteOutputWindow()
{
  static std::once_flag once;
  std::call_once(once,
    []
    {
      vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
      vtkNew<vtkISRRoutingOutputWindow> window;
      vtkOutputWindow::SetInstance(window);
    });
}

vtkISRErrorCollector::vtkISRErrorCollector()
{
  this->Observer->SetClientData(this);
  this->Observer->SetCallback([](vtkObject*, unsigned long, void* self, void* callData)
    { static_cast<vtkISRErrorCollector*>(self)->Add(MessageOf(static_cast<const char*>(callData))); });
}

vtkISRErrorCollector::~vtkISRErrorCollector()
{
  this->ForgetAll();
}

void vtkISRErrorCollector::Observe(vtkObject* object)
{
  if (object)
    this->Observed.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, this->Observer));
}

void vtkISRErrorCollector::ForgetAll()
{
  // Observed objects are kept alive by their owners for as long as they are observed (the
  // scene view forgets a reader before releasing it).
  for (const auto& [object, tag] : this->Observed)
    object->RemoveObserver(tag);
  this->Observed.clear();
}

void vtkISRErrorCollector::Add(const std::string& message)
{
  if (message.empty() || message.find("returned failure for request") != std::string::npos)
    return;
  if (std::find(this->Messages.begin(), this->Messages.end(), message) == this->Messages.end())
    this->Messages.push_back(message);
}

std::string vtkISRErrorCollector::Joined() const
{
  std::string text;
  for (const auto& line : this->Messages)
    text += (text.empty() ? "" : "\n") + line;
  return text;
}

std::string vtkISRErrorCollector::MessageOf(const char* text)
{
  std::string message = text ? text : "";
  const auto newline = message.find('\n');
  if (newline != std::string::npos)
  {
    const auto object = message.find("): ", newline);
    message = object != std::string::npos ? message.substr(object + 3) : message.substr(newline + 1);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
    message.pop_back();
  return message;
}
