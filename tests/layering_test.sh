#!/usr/bin/env bash
# The layering the build enforces (docs/ARCHITECTURE.md, "Folders and what each may include"): a wrong-way include does not compile, public
# headers keep nlohmann-json out, the engine includes nothing from editor/ or tools/.
set -u
build=$1 src=$2
fails=0
out=$(cmake --build "$build" --target scree_layering_probe 2>&1); rc=$?
if [[ $rc -ne 0 && $out == *"render/Renderer.h: No such file or directory"* ]]; then
    echo "ok   scene/ cannot include render/Renderer.h"
else
    echo "FAIL the wrong-way include built (or failed for another reason): $out" | head -5; fails=$((fails+1))
fi
# Public headers: only the *Json.h helpers (internal to .cpp files) may include nlohmann-json.
bad=$(grep -rlE '#include [<"](nlohmann/json|core/Json\.h|core/PropertyJson\.h|deposit/DepositJson\.h)' "$src/engine" --include='*.h' | grep -vE '/(Json|PropertyJson|DepositJson|TimelineJson)\.h$' || true)
if [[ -z $bad ]]; then echo "ok   no public header includes nlohmann-json"; else echo "FAIL headers include nlohmann-json: $bad"; fails=$((fails+1)); fi
bad=$(grep -rlE '#include [<"](editor|tools)/' "$src/engine" || true)
if [[ -z $bad ]]; then echo "ok   engine/ includes nothing from editor/ or tools/"; else echo "FAIL $bad"; fails=$((fails+1)); fi
bad=$(grep -rlE '#include <(epoxy|GL|EGL|GLFW)/' "$src/engine" "$src/editor" "$src/tools" | grep -v '^'"$src"'/engine/render/' || true)
if [[ -z $bad ]]; then echo "ok   GL headers only in engine/render"; else echo "FAIL GL headers outside render/: $bad"; fails=$((fails+1)); fi
[[ $fails -eq 0 ]]
