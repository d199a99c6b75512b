/* Faulty controller plugins for tests/test_plugin.cpp, one per FAULT (set by
 * tests/CMakeLists.txt): each is what a user may hand the loader by mistake, or a
 * controller that fails at run time. Otherwise a constant current of 0.5 A. */
#include <math.h>
#include <stddef.h>

#include "mrknee_controller.h"

#define FAULT_NO_STEP 1       /* mrknee_controller_step missing */
#define FAULT_WRONG_VERSION 2 /* reports a later version */
#define FAULT_NAN_LATE 3      /* NaN from t = 0.5 s */
#define FAULT_STATUS_LATE 4   /* a nonzero status from t = 0.5 s */
#define FAULT_OVER_RANGE 5    /* a constant 5 A: beyond the coil's 2 A */
#define FAULT_OLD_VERSION 6   /* reports the version before this header's */
#define FAULT_ECHO_DAMPER 7   /* not a fault: 0.5 A, its sliding surface the damper's z (mm) */

static int instance;

int mrknee_controller_api_version(void) {
  return FAULT == FAULT_WRONG_VERSION ? MRKNEE_CONTROLLER_API_VERSION + 1
         : FAULT == FAULT_OLD_VERSION ? MRKNEE_CONTROLLER_API_VERSION - 1
                                      : MRKNEE_CONTROLLER_API_VERSION;
}

void* mrknee_controller_init(const mrknee_controller_setup* setup, char* error, size_t error_size) {
  (void)setup, (void)error, (void)error_size;
  return &instance;
}

#if FAULT != FAULT_NO_STEP
int mrknee_controller_step(void* handle, const mrknee_measurement* m, mrknee_command* out) {
  (void)handle;
  out->kind = MRKNEE_COMMAND_CURRENT;
  out->value = FAULT == FAULT_OVER_RANGE ? 5.0 : 0.5;
  if (m->t_s >= 0.5 && FAULT == FAULT_NAN_LATE) out->value = nan("");
  if (m->t_s >= 0.5 && FAULT == FAULT_STATUS_LATE) return 7;
  if (FAULT == FAULT_ECHO_DAMPER) out->sliding_surface = m->damper_state.z_mm;
  return 0;
}
#endif

void mrknee_controller_reset(void* handle) { (void)handle; }
void mrknee_controller_destroy(void* handle) { (void)handle; }
