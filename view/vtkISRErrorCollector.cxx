#include "vtkISRErrorCollector.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkObject.h"

#include <algorithm>
#include <cctype>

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
