/* Stand-ins for libOSMesa.so.8, put first on LD_LIBRARY_PATH by the tests to check that
   `tacsim render` skips with exit status 3 instead of crashing or prompting:
   - default: context creation fails (no OSMesa context can be made);
   - TACSIM_FAKE_OSMESA_CURRENT: a "context" is made current but the library has no GL entry
     points, so MuJoCo's mjr_makeContext reports an error (pitfall P4). */
#include <stddef.h>

static int fake_context;

void* OSMesaCreateContextExt(unsigned format, int depth, int stencil, int accum, void* share) {
  (void)format, (void)depth, (void)stencil, (void)accum, (void)share;
#ifdef TACSIM_FAKE_OSMESA_CURRENT
  return &fake_context;
#else
  (void)fake_context;
  return NULL;
#endif
}

unsigned char OSMesaMakeCurrent(void* context, void* buffer, unsigned type, int width,
                                int height) {
  (void)context, (void)buffer, (void)type, (void)width, (void)height;
#ifdef TACSIM_FAKE_OSMESA_CURRENT
  return 1;
#else
  return 0;
#endif
}

void OSMesaDestroyContext(void* context) { (void)context; }
