# Redocly's recommended rules, less one: gridsweep has no licence to name yet,
# and an invented one in the document would be worse than none.
extends:
  - recommended
rules:
  info-license: off
  # PlanResult is what `gridsweep plan` prints (docs/examples/*.response.json):
  # no route answers it, but the contract test and integrators validate it.
  no-unused-components: off
