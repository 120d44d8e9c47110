// This file is part of the beem module. See README.md at the top of the repository.
#include "call_workspace.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

CallWorkspace& callWorkspace() {
    static thread_local CallWorkspace workspace;
    return workspace;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv
