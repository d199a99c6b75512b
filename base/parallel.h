// The one parallel runner (issue 24: compare had a second pool that caught
// nothing, so an exception in a worker ended in std::terminate). Sweeps and
// compare hand their conditions out through it.
#pragma once

#include <cstddef>
#include <functional>

namespace mrknee {

// Runs body(i) for every i in [0, n) on up to `jobs` threads (0: the hardware
// threads), the calling thread among them; each i is handed out once, in
// increasing order. The first exception a call throws stops the handing out
// (calls already running finish) and is rethrown here once every thread has
// joined; later ones are dropped. `first`, when given, runs on the calling
// thread before it takes an i, while the other threads already work; an
// exception from it stops the handing out the same way.
void parallelFor(std::size_t n, int jobs, const std::function<void(std::size_t)>& body,
                 const std::function<void()>& first = {});

}  // namespace mrknee
