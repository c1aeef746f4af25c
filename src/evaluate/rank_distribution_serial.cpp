// rank_distribution.hpp without MPI (SMCTUNE_WITH_MPI off or MPI not found): one rank.
#include "evaluate/rank_distribution.hpp"

namespace smctune {

bool built_with_mpi() { return false; }
int rank_count() { return 1; }
int this_rank() { return 0; }

RankSession::RankSession(int&, char**&) {}
RankSession::~RankSession() = default;
int RankSession::serve(const RequestHandler&) { return 0; }  // one rank: never a worker

std::vector<std::string> exchange_with_ranks(char, std::string_view, const std::function<std::string()>& local) {
  detail::throw_if_debug_failure(0);
  return {local()};
}

std::vector<std::string> exchange_with_claims(char, std::string_view, std::size_t units,
                                              const std::function<std::string(UnitClaims&)>& local) {
  detail::throw_if_debug_failure(0);
  UnitLedger ledger(units, 1);
  LedgerClaims claims(ledger, 0, thread_limit());
  return {local(claims)};
}

}  // namespace smctune
