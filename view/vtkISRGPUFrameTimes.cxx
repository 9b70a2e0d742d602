#include "vtkISRGPUFrameTimes.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

vtkISRGPUFrameTimes::vtkISRGPUFrameTimes(std::size_t capacity)
  : Timer(new vtkOpenGLRenderTimer)
  , Times(capacity)
{
  this->StartObserver->SetClientData(this);
  this->StartObserver->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<vtkISRGPUFrameTimes*>(self)->Start(); });
  this->EndObserver->SetClientData(this);
  this->EndObserver->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<vtkISRGPUFrameTimes*>(self)->Stop(); });
}

vtkISRGPUFrameTimes::~vtkISRGPUFrameTimes()
{
  this->Detach();
  // Without a window (Detach found none) the queries went with their context: nothing to free.
  if (this->Timer && (this->Timer->Started() || this->Timer->Stopped()))
    this->Timer.release(); // NOLINT: deleting it would call OpenGL without a context
}

void vtkISRGPUFrameTimes::Attach(vtkRenderer* renderer)
{
  this->Detach();
  this->Renderer = renderer;
  if (renderer)
  {
    this->StartTag = renderer->AddObserver(vtkCommand::StartEvent, this->StartObserver);
    this->EndTag = renderer->AddObserver(vtkCommand::EndEvent, this->EndObserver);
  }
}

void vtkISRGPUFrameTimes::Detach()
{
  if (!this->Renderer)
    return;
  this->Renderer->RemoveObserver(this->StartTag);
  this->Renderer->RemoveObserver(this->EndTag);
  if (vtkRenderWindow* window = this->Renderer->GetRenderWindow())
  {
    window->MakeCurrent();
    this->Timer->ReleaseGraphicsResources();
  }
  this->Renderer = nullptr;
}

void vtkISRGPUFrameTimes::Start()
{
  if (!this->Checked)
  {
    this->Supported = vtkOpenGLRenderTimer::IsSupported();
    this->Checked = true;
  }
  if (this->Supported && !this->Renderer->GetSelector())
    this->Timer->ReusableStart();
}

void vtkISRGPUFrameTimes::Stop()
{
  if (!this->Supported || this->Renderer->GetSelector() || !this->Timer->Started())
    return;
  this->Timer->ReusableStop();
  // The result of an earlier frame, when the GPU has it; never a wait.
  const float seconds = this->Timer->GetReusableElapsedSeconds();
  if (seconds > 0)
    this->Times.Add(1000.0 * seconds);
}
