#include "sim/CvodeIntegrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace tmsarch {

struct CvodeIntegrator::Impl {
  int size = 0;
  Rhs rhs;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  bool initialised = false;
  double rtol = 1e-5;
  long rhsBefore = 0, stepsBefore = 0;  // counters of earlier starts (CVodeReInit resets them)
};

namespace {

constexpr double kDeltaGammaMax = 5.0;
constexpr long kLSetupFrequency = 100;

int callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* rhs = static_cast<CvodeIntegrator::Rhs*>(user);
  (*rhs)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

std::string flagMessage(const char* what, int flag) {
  return std::string("CVODE ") + what + " failed: " + CVodeGetReturnFlagName(flag);
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(int size, Rhs rhs, double relativeTolerance,
                                 const std::vector<double>& absoluteTolerance)
    : impl_(new Impl) {
  impl_->size = size;
  impl_->rhs = std::move(rhs);
  impl_->rtol = relativeTolerance;
  SUNContext_Create(nullptr, &impl_->context);
  impl_->y = N_VNew_Serial(size, impl_->context);
  impl_->abstol = N_VNew_Serial(size, impl_->context);
  double* a = N_VGetArrayPointer(impl_->abstol);
  for (int i = 0; i < size; ++i) a[i] = absoluteTolerance.at(i);
  impl_->matrix = SUNDenseMatrix(size, size, impl_->context);
  impl_->solver = SUNLinSol_Dense(impl_->y, impl_->matrix, impl_->context);
  impl_->cvode = CVodeCreate(CV_BDF, impl_->context);
}

CvodeIntegrator::~CvodeIntegrator() {
  if (impl_->cvode) CVodeFree(&impl_->cvode);
  if (impl_->solver) SUNLinSolFree(impl_->solver);
  if (impl_->matrix) SUNMatDestroy(impl_->matrix);
  if (impl_->abstol) N_VDestroy(impl_->abstol);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->context) SUNContext_Free(&impl_->context);
  delete impl_;
}

bool CvodeIntegrator::start(double t0, const double* y0, std::string* error) {
  double* y = N_VGetArrayPointer(impl_->y);
  for (int i = 0; i < impl_->size; ++i) y[i] = y0[i];
  int flag;
  if (!impl_->initialised) {
    flag = CVodeInit(impl_->cvode, callback, t0, impl_->y);
    if (flag != CV_SUCCESS) return *error = flagMessage("init", flag), false;
    CVodeSetUserData(impl_->cvode, &impl_->rhs);
    CVodeSVtolerances(impl_->cvode, impl_->rtol, impl_->abstol);
    flag = CVodeSetLinearSolver(impl_->cvode, impl_->solver, impl_->matrix);
    if (flag != CV_SUCCESS) return *error = flagMessage("linear solver setup", flag), false;
    CVodeSetMaxNumSteps(impl_->cvode, 20000);
    // The networks are small but dense LU dominates the cost: refactor the
    // iteration matrix only when the step size changed a lot (measured in
    // tests/bench/SimBench.cpp, see resources/calibration.md).
    CVodeSetDeltaGammaMaxLSetup(impl_->cvode, kDeltaGammaMax);
    CVodeSetLSetupFrequency(impl_->cvode, kLSetupFrequency);
    impl_->initialised = true;
  } else {
    impl_->rhsBefore = rhsEvaluations();
    impl_->stepsBefore = steps();
    flag = CVodeReInit(impl_->cvode, t0, impl_->y);
    if (flag != CV_SUCCESS) return *error = flagMessage("reinit", flag), false;
  }
  return true;
}

bool CvodeIntegrator::advance(double tout, double* y, std::string* error) {
  CVodeSetStopTime(impl_->cvode, tout);
  double reached = 0;
  const int flag = CVode(impl_->cvode, tout, impl_->y, &reached, CV_NORMAL);
  if (flag < 0) {
    *error = flagMessage("step", flag) + " at t = " + std::to_string(reached) + " s";
    return false;
  }
  const double* src = N_VGetArrayPointer(impl_->y);
  for (int i = 0; i < impl_->size; ++i) y[i] = src[i];
  return true;
}

long CvodeIntegrator::rhsEvaluations() const {
  long f = 0, fls = 0;
  CVodeGetNumRhsEvals(impl_->cvode, &f);
  CVodeGetNumLinRhsEvals(impl_->cvode, &fls);
  return impl_->rhsBefore + f + fls;
}

long CvodeIntegrator::steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->cvode, &n);
  return impl_->stepsBefore + n;
}

}  // namespace tmsarch
