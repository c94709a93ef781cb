#!/usr/bin/env python3
"""A Python client of the HoloStep C ABI through ctypes (docs/c-api.md, "Python"), and a test of
it against the INSTALLED library: plan a repositioning with the built-in model, animate the
built-in mannequin, and compare both ankles' positions at eleven times of the plan with the
runtime's own C++ numbers (the reference program); holostep_plan_json must answer the bytes
`holostep plan` prints; a two-thread batch must pose as one-by-one calls; bad input must come back
as a status with a message.

  python_client.py --lib PREFIX/lib/libholostep.so --reference holostep_plugin_reference
                   --holostep build/bin/holostep [--request DX DY GAMMA_DEG FOOT]
"""
import argparse
import ctypes as C
import math
import subprocess
import sys

OK, NULL_POINTER, INVALID_HANDLE, NON_FINITE, BUFFER_TOO_SMALL = 0, 1, 2, 4, 6
MAX_FOOTPRINTS = 16


class GroundPose(C.Structure):
    _fields_ = [("x_m", C.c_float), ("y_m", C.c_float), ("heading_rad", C.c_float)]


class RestPose(C.Structure):
    _fields_ = [("pelvis", GroundPose), ("left", GroundPose), ("right", GroundPose)]


class PlanRequest(C.Structure):
    _fields_ = [("size", C.c_uint32), ("starting_foot", C.c_int32), ("step_count", C.c_int32),
                ("strategy", C.c_int32), ("placement", C.c_int32), ("subject", C.c_int32),
                ("goal_frame", C.c_int32), ("has_start", C.c_int32), ("seed", C.c_uint64),
                ("variability", C.c_float), ("body_height_m", C.c_float), ("goal", GroundPose),
                ("start", RestPose)]


class PlanInfo(C.Structure):
    _fields_ = [("size", C.c_uint32), ("starting_foot", C.c_int32), ("step_count", C.c_int32),
                ("strategy", C.c_int32), ("strategy_from_exemplar", C.c_int32),
                ("extrapolated", C.c_int32), ("model_used", C.c_int32), ("placement", C.c_int32),
                ("footprint_count", C.c_int32), ("override_count", C.c_int32),
                ("p_left", C.c_float), ("p_step_count", C.c_float * (MAX_FOOTPRINTS + 1)),
                ("p_strategy", C.c_float * 3), ("duration_s", C.c_float),
                ("body_height_m", C.c_float), ("variability", C.c_float), ("seed", C.c_uint64),
                ("start", RestPose), ("final_pose", RestPose)]


class Footprint(C.Structure):
    _fields_ = [("foot", C.c_int32), ("kind", C.c_int32), ("pivot", C.c_int32),
                ("pose", GroundPose), ("lift_s", C.c_float), ("land_s", C.c_float)]


class CharacterInfo(C.Structure):
    _fields_ = [("size", C.c_uint32), ("joint_count", C.c_int32), ("pelvis", C.c_int32),
                ("root_motion", C.c_int32), ("legs", (C.c_int32 * 4) * 2),
                ("rest_height_m", C.c_float), ("ground_height_m", C.c_float)]


# The layouts docs/c-api.md gives (and the library checks with static_assert).
SIZES = {PlanRequest: 96, PlanInfo: 216, Footprint: 32, CharacterInfo: 56, GroundPose: 12}

Handle = C.c_void_p


def load(path):
    lib = C.CDLL(path)
    P = C.POINTER
    protos = {
        "holostep_last_error": (C.c_char_p, []),
        "holostep_status_name": (C.c_char_p, [C.c_int]),
        "holostep_version": (C.c_int, [P(C.c_uint32)] * 4),
        "holostep_live_handle_count": (C.c_int, [P(C.c_size_t)]),
        "holostep_plan_request_init": (C.c_int, [P(PlanRequest)]),
        "holostep_model_load_default": (C.c_int, [P(Handle)]),
        "holostep_model_destroy": (C.c_int, [Handle]),
        "holostep_character_load_mannequin": (C.c_int, [P(Handle)]),
        "holostep_character_info_get": (C.c_int, [Handle, P(CharacterInfo)]),
        "holostep_character_destroy": (C.c_int, [Handle]),
        "holostep_plan_create": (C.c_int, [Handle, P(PlanRequest), P(Handle)]),
        "holostep_plan_info_get": (C.c_int, [Handle, P(PlanInfo)]),
        "holostep_plan_footprints": (C.c_int, [Handle, P(Footprint), C.c_size_t, P(C.c_size_t)]),
        "holostep_plan_destroy": (C.c_int, [Handle]),
        "holostep_plan_json": (C.c_int, [C.c_char_p, C.c_char_p, C.c_size_t, P(C.c_size_t)]),
        "holostep_agent_create": (C.c_int, [Handle, Handle, C.c_void_p, P(Handle)]),
        "holostep_agent_duration": (C.c_int, [Handle, P(C.c_float)]),
        "holostep_agent_evaluate": (C.c_int, [Handle, C.c_float, C.c_void_p, P(C.c_float),
                                              C.c_size_t]),
        "holostep_agents_evaluate": (C.c_int, [P(Handle), C.c_size_t, P(C.c_float), C.c_void_p,
                                               P(C.c_float), C.c_size_t, C.c_int32]),
        "holostep_agent_destroy": (C.c_int, [Handle]),
    }
    for name, (restype, argtypes) in protos.items():
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = restype, argtypes
    return lib


class Failed(Exception):
    pass


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True)
    ap.add_argument("--reference", required=True)
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--request", nargs=4, default=["0.3", "0.2", "90", "left"])
    ap.add_argument("--tolerance-m", type=float, default=1e-6)
    args = ap.parse_args(argv)
    dx, dy, gamma_deg, foot = (float(args.request[0]), float(args.request[1]),
                               float(args.request[2]), args.request[3])
    lib = load(args.lib)

    def check(status, what):
        if status != OK:
            raise Failed(f"{what}: {lib.holostep_status_name(status).decode()} "
                         f"({lib.holostep_last_error().decode()})")

    def require(ok, what):
        if not ok:
            raise Failed(f"check failed: {what}")

    for struct, size in SIZES.items():
        require(C.sizeof(struct) == size, f"sizeof({struct.__name__}) == {size}")
    abi, major, minor, patch = (C.c_uint32() for _ in range(4))
    check(lib.holostep_version(C.byref(abi), C.byref(major), C.byref(minor), C.byref(patch)),
          "holostep_version")
    print(f"libholostep {major.value}.{minor.value}.{patch.value} (ABI {abi.value}) from "
          f"{args.lib}")
    require(abi.value == 1, "ABI 1")
    live_at_start = C.c_size_t()
    check(lib.holostep_live_handle_count(C.byref(live_at_start)), "holostep_live_handle_count")

    # Bad input: a status and a message, no crash.
    require(lib.holostep_model_load_default(None) == NULL_POINTER, "NULL out is refused")
    require(b"out: NULL" in lib.holostep_last_error(), "the message names the argument")

    model, character, plan, agent = Handle(), Handle(), Handle(), Handle()
    check(lib.holostep_model_load_default(C.byref(model)), "holostep_model_load_default")
    check(lib.holostep_character_load_mannequin(C.byref(character)), "load_mannequin")
    info = CharacterInfo(size=C.sizeof(CharacterInfo))
    check(lib.holostep_character_info_get(character, C.byref(info)), "character_info_get")

    request = PlanRequest()
    check(lib.holostep_plan_request_init(C.byref(request)), "holostep_plan_request_init")
    request.goal = GroundPose(dx, dy, gamma_deg * math.pi / 180.0)
    request.starting_foot = {"auto": 0, "left": 1, "right": 2}[foot]
    check(lib.holostep_plan_create(model, C.byref(request), C.byref(plan)), "plan_create")
    plan_info = PlanInfo(size=C.sizeof(PlanInfo))
    check(lib.holostep_plan_info_get(plan, C.byref(plan_info)), "plan_info_get")
    footprints = (Footprint * MAX_FOOTPRINTS)()
    count = C.c_size_t()
    check(lib.holostep_plan_footprints(plan, footprints, MAX_FOOTPRINTS, C.byref(count)),
          "plan_footprints")
    print(f"plan: {plan_info.step_count} steps, starting foot "
          f"{'left' if plan_info.starting_foot == 0 else 'right'}, {plan_info.duration_s:.2f} s")
    require(count.value == plan_info.footprint_count, "footprints as the info says")
    if foot != "auto":
        require(plan_info.starting_foot == {"left": 0, "right": 1}[foot], "the requested foot")

    check(lib.holostep_agent_create(character, plan, None, C.byref(agent)), "agent_create")
    duration = C.c_float()
    check(lib.holostep_agent_duration(agent, C.byref(duration)), "agent_duration")
    joints = info.joint_count
    models = (C.c_float * (16 * joints))()
    ankles = (info.legs[0][2], info.legs[1][2])
    got = []
    for k in range(11):
        # The same float as C's `duration * (float)k / 10.0f` (each step rounded to float).
        t = C.c_float(C.c_float(duration.value * k).value / 10.0)
        check(lib.holostep_agent_evaluate(agent, t, None, models, joints), "agent_evaluate")
        row = [t.value]
        for a in ankles:
            row += [models[16 * a + 12], models[16 * a + 13], models[16 * a + 14]]
        got.append(row)

    ref = subprocess.run([args.reference] + args.request, capture_output=True, text=True,
                         timeout=120)
    require(ref.returncode == 0, f"the reference runs ({ref.stderr.strip()})")
    want = [[float(v) for v in line.split()[1:]] for line in ref.stdout.splitlines()
            if line.startswith("pose ")]
    require(len(want) == 11, "11 reference poses")
    worst = 0.0
    for g, w in zip(got, want):
        require(abs(g[0] - w[0]) <= 1e-6 * max(1.0, abs(w[0])), f"same time {g[0]} vs {w[0]}")
        worst = max(worst, max(abs(a - b) for a, b in zip(g[1:], w[1:])))
    travel = max(abs(a - b) for a, b in zip(got[0][1:], got[-1][1:]))
    print(f"ankles: largest difference from the C++ runtime {worst:.3g} m over 11 times "
          f"(feet travel {travel:.3f} m)")
    require(worst <= args.tolerance_m, f"ankles within {args.tolerance_m} m of the runtime")
    require(travel > 0.01, "the ankles move")

    # A two-thread batch of three agents poses as one-by-one calls.
    batch = (Handle * 3)(agent, agent, agent)
    times = (C.c_float * 3)(0.0, duration.value / 2, duration.value)
    all_models = (C.c_float * (3 * 16 * joints))()
    check(lib.holostep_agents_evaluate(batch, 3, times, None, all_models, 3 * joints, 2),
          "agents_evaluate")
    for i in range(3):
        check(lib.holostep_agent_evaluate(agent, times[i], None, models, joints), "evaluate")
        require(list(all_models[16 * joints * i:16 * joints * (i + 1)]) == list(models),
                "batch pose == one-by-one pose")

    # holostep_plan_json answers what `holostep plan` prints, byte for byte.
    request_json = (f'{{"to": [{dx!r}, {dy!r}, {gamma_deg!r}], "foot": "{foot}", '
                    f'"seed": 3, "variability": 0.5}}').encode()
    needed = C.c_size_t()
    require(lib.holostep_plan_json(request_json, None, 0, C.byref(needed)) == BUFFER_TOO_SMALL,
            "asks for a buffer")
    out = C.create_string_buffer(needed.value + 1)
    check(lib.holostep_plan_json(request_json, out, len(out), C.byref(needed)), "plan_json")
    cli = subprocess.run([args.holostep, "plan", "--to", f"{dx!r},{dy!r},{gamma_deg!r}",
                          "--foot", foot, "--seed", "3", "--variability", "0.5"],
                         capture_output=True, timeout=120)
    require(cli.returncode == 0, f"holostep plan runs ({cli.stderr.decode().strip()})")
    require(out.raw[:needed.value] == cli.stdout,
            "holostep_plan_json == `holostep plan` byte for byte")
    require(out.raw[needed.value] == 0, "NUL after the text")
    print(f"holostep_plan_json: {needed.value} bytes, same as `holostep plan`")

    for fn, h in ((lib.holostep_agent_destroy, agent), (lib.holostep_plan_destroy, plan),
                  (lib.holostep_character_destroy, character),
                  (lib.holostep_model_destroy, model)):
        check(fn(h), fn.__name__)
    require(lib.holostep_agent_destroy(agent) == INVALID_HANDLE, "a destroyed handle is refused")
    require(b"destroyed" in lib.holostep_last_error(), "and said so")
    live = C.c_size_t()
    check(lib.holostep_live_handle_count(C.byref(live)), "live_handle_count")
    require(live.value == live_at_start.value, "every handle destroyed")
    print("python client: all checks passed")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Failed as e:
        print(f"python_client: {e}", file=sys.stderr)
        sys.exit(1)
