"""Comparing a plan from the WebAssembly module with the same request's plan from the native
`holostep plan` (docs/viewer.md, "Same request, same plan"): the same keys, strings, booleans and
integers (choices, feet, counts, overrides), and every number within its tolerance: positions
(_m) 0.1 mm, headings (_deg) 0.01 degree, times (_s) 0.1 ms, other numbers (probabilities) 1e-5.
Shared by the node grid test and the browser test."""
import json

TOLERANCE = {"_m": 1e-4, "_deg": 0.01, "_s": 1e-4}
OTHER_TOLERANCE = 1e-5


def tolerance_of(key):
    for suffix, tol in TOLERANCE.items():
        if key.endswith(suffix):
            return tol
    return OTHER_TOLERANCE


def compare(native, wasm, path="", key="", worst=None):
    """Returns a list of differences (empty: the same plan); `worst` collects the largest numeric
    difference per tolerance class."""
    diffs = []
    if worst is None:
        worst = {}
    if isinstance(native, dict):
        if not isinstance(wasm, dict) or sorted(native) != sorted(wasm):
            return [f"{path or '.'}: keys {sorted(native)} vs {sorted(wasm) if isinstance(wasm, dict) else wasm}"]
        for k in native:
            diffs += compare(native[k], wasm[k], f"{path}.{k}", k, worst)
        return diffs
    if isinstance(native, list):
        if not isinstance(wasm, list) or len(native) != len(wasm):
            return [f"{path}: {len(native)} entries vs {len(wasm) if isinstance(wasm, list) else wasm}"]
        for i, (a, b) in enumerate(zip(native, wasm)):
            diffs += compare(a, b, f"{path}[{i}]", key, worst)
        return diffs
    if isinstance(native, bool) or isinstance(native, str) or native is None or \
            isinstance(wasm, bool) or isinstance(wasm, str) or wasm is None:
        return [] if native == wasm else [f"{path}: {native!r} vs {wasm!r}"]
    if isinstance(native, int) and isinstance(wasm, int) and key in ("step_count", "seed"):
        return [] if native == wasm else [f"{path}: {native} vs {wasm}"]
    tol = tolerance_of(key)
    d = abs(float(native) - float(wasm))
    cls = next((s for s in TOLERANCE if key.endswith(s)), "other")
    worst[cls] = max(worst.get(cls, 0.0), d)
    return [] if d <= tol else [f"{path}: {native} vs {wasm} (differs by {d:.3g}, tolerance {tol})"]


def compare_lines(native_text, wasm_text):
    """Compares two plan (or plan-error) JSON texts; returns (differences, byte_identical, worst)."""
    worst = {}
    a = json.loads(native_text)
    b = json.loads(wasm_text)
    if a.get("schema") == "holostep.plan-error/1" or b.get("schema") == "holostep.plan-error/1":
        same = a.get("schema") == b.get("schema") and a.get("error") == b.get("error")
        return ([] if same else [f"native {a.get('error', 'a plan')!r} vs wasm {b.get('error', 'a plan')!r}"],
                native_text.strip() == wasm_text.strip() or same, worst)
    return compare(a, b, worst=worst), native_text.strip() == wasm_text.strip(), worst
