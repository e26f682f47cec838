// The editor's command registry as the editor builds it, once per test binary.
#pragma once
#include "core/Commands.h"

namespace scree::editor::cmdtest {
inline const CommandRegistry& registry() {
    static const CommandRegistry r = [] {
        CommandRegistry x;
        registerCommands(x);
        return x;
    }();
    return r;
}
}  // namespace scree::editor::cmdtest
