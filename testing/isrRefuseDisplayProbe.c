/*
 * Preloaded (before isrXDisplayRetry) into the ParaView test of a refused display probe:
 * ISR_TEST_REFUSE_PROBE_ON_RANK=N refuses the X connections that ParaView's display probe
 * (vtkPVRenderingCapabilitiesInformation, in libvtkRemotingViews) makes on MPI rank N.
 *
 * That is what a refused connection did now and then on this machine's Xvfb: the probe failed
 * on one rank, ParaView turned parallel rendering off for the session without a word, and rank 0
 * rendered alone through IceT's compositing pass, waiting for the other ranks forever (ParaView's
 * own RenderView hangs or aborts the same way). Here it happens every time, so the ISR View's
 * handling of it (rendering on rank 0 without the compositor) is tested.
 */
#define _GNU_SOURCE
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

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
  return open(name);
}
