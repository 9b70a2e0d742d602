/*
 * Preloaded into the ParaView tests (pvpython, pvbatch, pvserver): retries XOpenDisplay.
 *
 * Why: the Xvfb of the test machines refuses a few per cent of connections made at the same
 * moment by several processes (connect fails with EAGAIN or the server resets it; measured
 * with three processes opening and closing displays in a loop: 1-6 % refused). ParaView
 * probes every rank's display once when a render view is created
 * (vtkPVRenderingCapabilitiesInformation). When that one probe is refused on one rank, it
 * silently turns parallel rendering off for the whole session, and rank 0 then renders alone
 * through the compositing pass, which waits for the other ranks forever (ParaView's own
 * RenderView hangs or aborts the same way). A refused connection is retried here; a display
 * that really does not exist still fails, after about a second.
 *
 * For the test of that failure itself, ISR_TEST_REFUSE_PROBE_ON_RANK=N refuses the probe's
 * connections (calls from libvtkRemotingViews, where the probe lives) on MPI rank N: the same
 * session state as a real refusal, every time.
 */
#define _GNU_SOURCE
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef Display* (*OpenDisplayFunction)(const char*);

static int RefusesProbe(const void* caller)
{
  const char* refused = getenv("ISR_TEST_REFUSE_PROBE_ON_RANK");
  const char* rank = getenv("OMPI_COMM_WORLD_RANK");
  if (!refused || !rank || strcmp(refused, rank) != 0)
    return 0;
  Dl_info info;
  return dladdr(caller, &info) && info.dli_fname && strstr(info.dli_fname, "libvtkRemotingViews");
}

Display* XOpenDisplay(const char* name)
{
  static OpenDisplayFunction open = NULL;
  if (!open)
    open = (OpenDisplayFunction)dlsym(RTLD_NEXT, "XOpenDisplay");
  if (!open || RefusesProbe(__builtin_return_address(0)))
    return NULL;
  Display* display = open(name);
  for (int attempt = 0; !display && attempt < 20; ++attempt)
  {
    const struct timespec pause = { 0, 50 * 1000 * 1000 };
    nanosleep(&pause, NULL);
    display = open(name);
  }
  return display;
}
