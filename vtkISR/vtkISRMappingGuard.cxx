#include "vtkISRMappingGuard.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>

#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

namespace
{
struct Slot
{
  std::atomic<bool> Used{ false };
  std::atomic<std::uintptr_t> Start{ 0 }; // 0: not (yet) guarded
  std::atomic<std::size_t> Size{ 0 };
  std::atomic<bool> Faulted{ false };
  char Message[320] = {}; // "PATH: truncated while mapped ...\n", written by the handler
  std::size_t MessageLength = 0;
};

Slot Slots[vtkISRMappingGuard::Capacity];
std::atomic<std::uint64_t> Faults{ 0 };
struct sigaction Previous;
std::once_flag Installed;

void PassOn(int signal, siginfo_t* info, void* context)
{
  if ((Previous.sa_flags & SA_SIGINFO) && Previous.sa_sigaction)
  {
    Previous.sa_sigaction(signal, info, context);
    return;
  }
  if (Previous.sa_handler != SIG_DFL && Previous.sa_handler != SIG_IGN && Previous.sa_handler)
  {
    Previous.sa_handler(signal);
    return;
  }
  // No handler before ours: the default action once the faulting access is retried.
  struct sigaction fallback;
  std::memset(&fallback, 0, sizeof(fallback));
  fallback.sa_handler = SIG_DFL;
  ::sigaction(SIGBUS, &fallback, nullptr);
}

void Handle(int signal, siginfo_t* info, void* context)
{
  const auto address = reinterpret_cast<std::uintptr_t>(info->si_addr);
  for (Slot& slot : Slots)
  {
    const std::uintptr_t start = slot.Start.load(std::memory_order_acquire);
    const std::size_t size = slot.Size.load(std::memory_order_acquire);
    if (start == 0 || address < start || address >= start + size)
      continue;
    void* zeros = ::mmap(reinterpret_cast<void*>(start), size, PROT_READ | PROT_WRITE,
      MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
    if (zeros == MAP_FAILED)
      break;
    Faults.fetch_add(1, std::memory_order_relaxed);
    if (!slot.Faulted.exchange(true))
    {
      const ssize_t ignored = ::write(STDERR_FILENO, slot.Message, slot.MessageLength);
      (void)ignored;
    }
    return;
  }
  PassOn(signal, info, context);
}

void Install()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_sigaction = Handle;
  action.sa_flags = SA_SIGINFO | SA_NODEFER;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGBUS, &action, &Previous);
}
}

int vtkISRMappingGuard::Register(void* address, std::size_t size, const std::string& path)
{
  std::call_once(Installed, Install);
  for (int i = 0; i < Capacity; ++i)
  {
    Slot& slot = Slots[i];
    bool expected = false;
    if (!slot.Used.compare_exchange_strong(expected, true))
      continue;
    const std::string message =
      path + ": truncated or rewritten while mapped; its data now reads as zeros until it is read again\n";
    slot.MessageLength = std::min(message.size(), sizeof(slot.Message));
    std::memcpy(slot.Message, message.data(), slot.MessageLength);
    if (slot.MessageLength == sizeof(slot.Message))
      slot.Message[sizeof(slot.Message) - 1] = '\n';
    slot.Faulted.store(false);
    slot.Size.store(size, std::memory_order_release);
    slot.Start.store(reinterpret_cast<std::uintptr_t>(address), std::memory_order_release);
    return i;
  }
  return -1;
}

void vtkISRMappingGuard::Unregister(int slot)
{
  if (slot < 0 || slot >= Capacity)
    return;
  Slots[slot].Start.store(0, std::memory_order_release);
  Slots[slot].Size.store(0, std::memory_order_release);
  Slots[slot].Used.store(false, std::memory_order_release);
}

bool vtkISRMappingGuard::HasFaulted(int slot)
{
  return slot >= 0 && slot < Capacity && Slots[slot].Faulted.load();
}

std::uint64_t vtkISRMappingGuard::GetFaultCount()
{
  return Faults.load(std::memory_order_relaxed);
}
