#pragma once

#include <memory>

namespace cellfly::core::global {

class GlobalNetwork;

namespace detail {
class SearchStrategy;
class SearchWorkspace;
}  // namespace detail

/// The storage a GlobalNetwork's queries reuse from one to the next (the search's labels,
/// heaps and marks), made for one network and sized for it. A query reads the network and
/// writes only its workspace: threads that each own a workspace may query one const network
/// at once. Making one touches its storage for the first time (about 13 MB on hex1000 at
/// L = 100,000, as long as a whole query), so keep it for the network's lifetime rather than
/// make one per query. A workspace may only serve the network it was made for (query throws
/// std::invalid_argument otherwise); moving the network keeps its workspaces valid.
class QueryWorkspace {
 public:
  explicit QueryWorkspace(const GlobalNetwork& network);
  ~QueryWorkspace();
  QueryWorkspace(QueryWorkspace&&) noexcept;
  QueryWorkspace& operator=(QueryWorkspace&&) noexcept;
  QueryWorkspace(const QueryWorkspace&) = delete;
  QueryWorkspace& operator=(const QueryWorkspace&) = delete;

 private:
  friend class GlobalNetwork;
  const detail::SearchStrategy* strategy_ = nullptr;  // the network's search it was made for (none: degenerate)
  std::unique_ptr<detail::SearchWorkspace> search_;
};

}  // namespace cellfly::core::global
