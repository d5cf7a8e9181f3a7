/* The entry points of the NLopt algorithms that cmake/nlopt.cmake does not compile (all but
   SLSQP: the luksan ones are LGPL, the others unused), which NLopt's optimize.c calls by the
   algorithm chosen in nlopt_create. Each refuses, as NLopt does an invalid argument: an
   optimization with any of them returns NLOPT_INVALID_ARGS. Their declarations are NLopt's own
   headers, so that a signature that differs does not compile. */
#include "auglag.h"
#include "bobyqa.h"
#include "cdirect.h"
#include "cobyla.h"
#include "crs.h"
#include "direct.h"
#include "esch.h"
#include "isres.h"
#include "luksan.h"
#include "mlsl.h"
#include "mma.h"
#include "neldermead.h"
#include "newuoa.h"
#include "praxis.h"

/* A stub uses none of its parameters. */
#pragma GCC diagnostic ignored "-Wunused-parameter"

nlopt_result auglag_minimize(int n, nlopt_func f, void* f_data, int m, nlopt_constraint* fc, int p,
                             nlopt_constraint* h, const double* lb, const double* ub, double* x,
                             double* minf, nlopt_stopping* stop, nlopt_opt sub_opt,
                             int sub_has_fc) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result bobyqa(int n, int npt, double* x, const double* lb, const double* ub, const double* dx,
                    nlopt_stopping* stop, double* minf, nlopt_func f, void* f_data) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result ccsa_quadratic_minimize(unsigned n, nlopt_func f, void* f_data, unsigned m,
                                     nlopt_constraint* fc, nlopt_precond pre, const double* lb,
                                     const double* ub, double* x, double* minf,
                                     nlopt_stopping* stop, nlopt_opt dual_opt, int inner_maxeval,
                                     unsigned verbose) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result cdirect(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                     double* x, double* minf, nlopt_stopping* stop, double magic_eps,
                     int which_alg) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result cdirect_unscaled(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                              double* x, double* minf, nlopt_stopping* stop, double magic_eps,
                              int which_alg) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result chevolutionarystrategy(unsigned n, nlopt_func f, void* f_data, const double* lb,
                                    const double* ub, double* x, double* minf, nlopt_stopping* stop,
                                    unsigned np, unsigned no) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result cobyla_minimize(unsigned n, nlopt_func f, void* f_data, unsigned m,
                             nlopt_constraint* fc, unsigned p, nlopt_constraint* h,
                             const double* lb, const double* ub, double* x, double* minf,
                             nlopt_stopping* stop, const double* dx) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result crs_minimize(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                          double* x, double* minf, nlopt_stopping* stop, int population,
                          int random) {
  return NLOPT_INVALID_ARGS;
}

direct_return_code direct_optimize(direct_objective_func f, void* f_data, int dimension,
                                   const double* lower_bounds, const double* upper_bounds,
                                   double* x, double* minf, int max_feval, int max_iter,
                                   double start, double maxtime, double magic_eps,
                                   double magic_eps_abs, double volume_reltol, double sigma_reltol,
                                   int* force_stop, double fglobal, double fglobal_reltol,
                                   FILE* logfile, direct_algorithm algorithm) {
  return DIRECT_INVALID_ARGS;
}

nlopt_result isres_minimize(int n, nlopt_func f, void* f_data, int m, nlopt_constraint* fc, int p,
                            nlopt_constraint* h, const double* lb, const double* ub, double* x,
                            double* minf, nlopt_stopping* stop, int population) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result luksan_plis(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                         double* x, double* minf, nlopt_stopping* stop, int mf) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result luksan_plip(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                         double* x, double* minf, nlopt_stopping* stop, int mf, int method) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result luksan_pnet(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                         double* x, double* minf, nlopt_stopping* stop, int mf, int mos1,
                         int mos2) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result mlsl_minimize(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                           double* x, double* minf, nlopt_stopping* stop, nlopt_opt local_opt,
                           int Nsamples, int lds) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result mma_minimize(unsigned n, nlopt_func f, void* f_data, unsigned m, nlopt_constraint* fc,
                          const double* lb, const double* ub, double* x, double* minf,
                          nlopt_stopping* stop, nlopt_opt dual_opt, int inner_maxeval,
                          unsigned verbose) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result newuoa(int n, int npt, double* x, const double* lb, const double* ub, double rhobeg,
                    nlopt_stopping* stop, double* minf, newuoa_func calfun, void* calfun_data) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result nldrmd_minimize(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                             double* x, double* minf, const double* xstep, nlopt_stopping* stop) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result sbplx_minimize(int n, nlopt_func f, void* f_data, const double* lb, const double* ub,
                            double* x, double* minf, const double* xstep0, nlopt_stopping* stop) {
  return NLOPT_INVALID_ARGS;
}

nlopt_result praxis_(double t0, double machep, double h0, int n, double* x, praxis_func f,
                     void* f_data, nlopt_stopping* stop, double* minf) {
  return NLOPT_INVALID_ARGS;
}
