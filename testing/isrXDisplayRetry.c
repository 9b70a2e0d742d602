/*
 * Retries a refused XOpenDisplay: a test shim, never part of the product. ctest preloads it
 * (LD_PRELOAD, testing/CMakeLists.txt) into every test that opens a display and so into the isr,
 * isr-viewer and ParaView processes those tests start.
 *
 * Why: Xvfb refuses a few per cent of connections made at the same moment by several processes
 * (connect fails with EAGAIN or the server resets it; measured with three processes opening and
 * closing displays in a loop: 1-6 % refused, also with a bare Xvfb). A refused connection made
 * VTK abort ("bad X server connection") in tests that ran side by side, and in ParaView it
 * turned parallel rendering off for a whole session (see testing/isrRefuseDisplayProbe.c). A
 * display that really does not exist still fails, after about a second.
 */
#define _GNU_SOURCE
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <time.h>

typedef Display* (*OpenDisplayFunction)(const char*);

Display* XOpenDisplay(const char* name)
{
  static OpenDisplayFunction open = NULL;
  if (!open)
    open = (OpenDisplayFunction)dlsym(RTLD_NEXT, "XOpenDisplay");
  if (!open)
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
