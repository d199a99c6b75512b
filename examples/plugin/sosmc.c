/* The seed's second-order sliding mode controller (Zuo et al. 2021, eq. 16 to
 * 19) as a controller plugin in plain C99 against mrknee_controller.h: the
 * firmware story of issue 26. It is controllers/tracking_laws.cpp's SosmcLaw
 * written again operation for operation, so that its run gives the built-in
 * sosmc's metrics bit for bit (tests/test_plugin.cpp).
 *
 * Parameters (controller.plugin.params), the built-in defaults otherwise
 * (biomech/scenario.h, controller.sosmc.*): lambda (1/s), eps (rad/s^2),
 * mu1 (N m/s), mu2 (N m per sqrt(rad/s)).
 *
 * It asks for torques (MRKNEE_COMMAND_TORQUE), which the simulator's inverse
 * turns into currents, so it leaves mrknee_measurement.damper_state (header
 * version 2: Bouc-Wen's y and z) to that inverse; a plugin that commands
 * currents through an inverse of its own reads it there.
 *
 * All state is in the handle, so instances may run on several threads at once
 * (re-entrant). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mrknee_controller.h"

typedef struct sosmc {
  double lambda_per_s, eps_rad_s2, mu1_nm_per_s, mu2_nm;
  mrknee_nominal_model nominal;
  double sgn_integral_s; /* the integral of sgn(S) dt (eq. 19's first term) */
} sosmc;

static double sgn(double x) { return (x > 0.0) - (x < 0.0); }

/* M21 th1'' + M22 a + C2 + G2 plus the hip's acceleration acting like gravity
 * (controllers/shank_dynamics.h, controllers/tracking_laws.cpp's inverseDynamics). */
static double inverse_dynamics(const mrknee_nominal_model* n, const mrknee_measurement* m, double shank_acc) {
  const double m2 = n->shank_mass_kg, r2 = n->shank_com_m, l1 = n->thigh_length_m;
  const double theta1 = m->thigh_rad, theta2 = m->shank_rad, theta1_d = m->thigh_d;
  const double m22 = n->shank_inertia_kgm2 + m2 * r2 * r2;
  const double m21 = m2 * l1 * r2 * cos(theta1 - theta2);
  const double c2 = -m2 * l1 * r2 * sin(theta1 - theta2) * theta1_d * theta1_d;
  const double g2 = m2 * n->gravity_m_s2 * r2 * sin(theta2);
  const double hip = n->shank_mass_kg * n->shank_com_m * (m->hip_ax * cos(m->shank_rad) + m->hip_ay * sin(m->shank_rad));
  return m21 * m->thigh_dd + m22 * shank_acc + c2 + g2 + hip;
}

int mrknee_controller_api_version(void) { return MRKNEE_CONTROLLER_API_VERSION; }

void* mrknee_controller_init(const mrknee_controller_setup* setup, char* error, size_t error_size) {
  sosmc* c;
  size_t i;
  if (setup->api_version != MRKNEE_CONTROLLER_API_VERSION) {
    snprintf(error, error_size, "built for version %d", MRKNEE_CONTROLLER_API_VERSION);
    return NULL;
  }
  c = (sosmc*)calloc(1, sizeof *c);
  if (!c) return NULL;
  c->lambda_per_s = 20.0;
  c->eps_rad_s2 = 2.0;
  c->mu1_nm_per_s = 0.5;
  c->mu2_nm = 0.2;
  c->nominal = setup->nominal;
  for (i = 0; i < setup->n_params; ++i) {
    const char* key = setup->param_keys[i];
    const char* text = setup->param_values[i];
    char* end = NULL;
    const double v = strtod(text, &end);
    double* field = !strcmp(key, "lambda") ? &c->lambda_per_s
                    : !strcmp(key, "eps")  ? &c->eps_rad_s2
                    : !strcmp(key, "mu1")  ? &c->mu1_nm_per_s
                    : !strcmp(key, "mu2")  ? &c->mu2_nm
                                           : NULL;
    if (!field) {
      snprintf(error, error_size, "unknown parameter %s (expected lambda, eps, mu1, mu2)", key);
      free(c);
      return NULL;
    }
    if (end == text || *end != '\0' || !(v >= 0.0)) {
      snprintf(error, error_size, "parameter %s: expected a number >= 0, found '%s'", key, text);
      free(c);
      return NULL;
    }
    *field = v;
  }
  return c;
}

int mrknee_controller_step(void* handle, const mrknee_measurement* m, mrknee_command* out) {
  sosmc* c = (sosmc*)handle;
  const double e = m->shank_ref_rad - m->shank_rad, e_d = m->shank_ref_d - m->shank_d;
  const double s = c->lambda_per_s * e + e_d; /* eq. 18 */
  double tau_eq, tau_dis;
  /* Zero-order hold of sgn(S) over the coming period: the discrete integral. */
  c->sgn_integral_s += sgn(s) * m->dt_s;
  tau_eq = inverse_dynamics(&c->nominal, m, c->eps_rad_s2 * sgn(s) + c->lambda_per_s * e_d + m->shank_ref_dd); /* eq. 17 */
  tau_dis = c->mu1_nm_per_s * c->sgn_integral_s + c->mu2_nm * sqrt(fabs(s)) * sgn(s);                          /* eq. 19 */
  out->kind = MRKNEE_COMMAND_TORQUE;
  out->value = tau_eq + tau_dis; /* eq. 16 */
  out->sliding_surface = s;
  return 0;
}

void mrknee_controller_reset(void* handle) { ((sosmc*)handle)->sgn_integral_s = 0.0; }

void mrknee_controller_destroy(void* handle) { free(handle); }
