/*!
\ingroup PkgShearSeamlessParameterizationConcepts
\cgalConcept

What `Newton_optimizer::minimize()` tells while it runs: the symbolic analysis, every
iteration (with the time of its phases; the visitor may stop the run), the end. Progress bars,
logs, timings and cancellation are visitors; the optimizer's report holds only what the
optimization did. Derive from `Newton_visitor` (which does nothing) and override what you need.

\cgalHasModel `CGAL::Shear_seamless_parameterization::Newton_visitor`
\cgalHasModel `CGAL::Shear_seamless_parameterization::Newton_timing_visitor`
*/
class NewtonVisitor
{
public:
  /// called once the symbolic analysis is done (not when a held analysis is reused)
  void analysis_done(double seconds);
  /// called after every iteration; return false to stop (`Newton_stop::Callback`)
  bool iteration_done(const Newton_iteration& iteration, const Newton_iteration_times& times);
  /// called when `minimize()` returns
  void finished(const Newton_report& report);
};
