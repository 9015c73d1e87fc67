#pragma once
// Seams for distributed memory, serial today. A rank's nodes are [0, n_owned) owned and
// [n_owned, n_nodes) halo copies of nodes owned elsewhere; node loops that produce results
// (residual norms, loads) run over the owned nodes and reduce through the Communicator, and the
// solver exchanges halos at fixed points: the primitives W, their gradients and bounds, the
// limiter, and the assembled residual. With one rank every exchange is a no-op.
#include <vector>

namespace flexflight::aero {

struct Partition {
  int n_owned = 0;
  int n_nodes = 0;
  std::vector<long long> local_to_global;  ///< global node number of each local node
  /// Every node owned, local = global numbering.
  static Partition serial(int n);
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual double sum(double v) const = 0;
  virtual double max(double v) const = 0;
  /// Element-wise sum over the ranks, in place.
  virtual void sum(double* v, int n) const = 0;
  /// Halo entries of a node-blocked array (`stride` values per node) := their owners' values.
  virtual void exchangeHalo(const Partition& part, double* data, int stride) const = 0;
};

/// One rank: reductions return their argument, exchanges do nothing.
class SerialCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  double sum(double v) const override { return v; }
  double max(double v) const override { return v; }
  void sum(double*, int) const override {}
  void exchangeHalo(const Partition&, double*, int) const override {}
};

}  // namespace flexflight::aero
