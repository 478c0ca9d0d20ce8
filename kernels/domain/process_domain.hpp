#pragma once
// The domain of this build's runs: the MPI processes in MPI builds (SPHFRAC_MPI; one
// process is a plain run there), one process otherwise.
#include "domain/serial_domain.hpp"
#ifdef SPHFRAC_MPI
#include "domain/mpi_domain.hpp"
#endif

namespace sphfrac {

#ifdef SPHFRAC_MPI
template <class ExecSpace, int Dim>
using ProcessDomain = MpiDomain<ExecSpace, Dim>;
#else
template <class ExecSpace, int Dim>
using ProcessDomain = SerialDomain<ExecSpace, Dim>;
#endif

}  // namespace sphfrac
