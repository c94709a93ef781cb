"""`holostep preview` on bad input: each missing or mismatched file (plan, glTF, take, obstacles)
is named with the reason, exits 2 and leaves no folder (and no partial folder beside it); an
existing folder that is not
a preview is never replaced; a missing or incomplete staged viewer says where it looked and how
to stage it (exit 1). A good run writes every file the staged viewer lists, and a second run
replaces the first preview whole. No browser and no shared data are needed.

usage: preview_command_test.py --holostep BIN --viewer STAGED_VIEWER_DIR
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

import viewer_harness as vh
from glb_tools import read_glb, write_glb

FIXTURES = os.path.join(vh.HERE, "fixtures")
PLAN = os.path.join(FIXTURES, "turn_right_3_steps.plan.json")


def expect_refusal(holostep, args, out, code, *needles, env=None):
    proc = vh.run([holostep, "preview", *args, "--out", out], expect=code, env=env)
    for needle in needles:
        assert needle in proc.stderr, f"{needle!r} not in the error: {proc.stderr!r}"
    parent = os.path.dirname(out)
    assert not os.path.exists(out), f"{out} was written on a refused input"
    leftovers = [f for f in os.listdir(parent) if ".partial" in f or f.endswith(".old")] \
        if os.path.isdir(parent) else []
    assert not leftovers, f"partial folders left: {leftovers}"
    print(f"exit {code}: {proc.stderr.strip()}")


def variant(work, name, edit, source):
    doc, binary = read_glb(source)
    edit(doc)
    path = os.path.join(work, name)
    write_glb(path, doc, binary)
    return path


def body(args):
    holostep = args.holostep
    with tempfile.TemporaryDirectory(prefix="holostep-preview-cmd-") as work:
        glb = vh.figure_for(PLAN, work)
        take = vh.synthetic_take(holostep, "side-step-right", work)
        out = os.path.join(work, "out", "preview")
        base = ["--plan", PLAN, "--glb", glb]

        # Missing files, each named.
        expect_refusal(holostep, ["--plan", os.path.join(work, "nope.plan.json"), "--glb", glb], out,
                       2, "nope.plan.json", "cannot open")
        expect_refusal(holostep, ["--plan", PLAN, "--glb", os.path.join(work, "nope.glb")], out, 2,
                       "nope.glb", "cannot open")
        expect_refusal(holostep, [*base, "--take", os.path.join(work, "nope.take.json")], out, 2,
                       "nope.take.json", "cannot open")

        # Plans that are not plans, or that contradict themselves.
        expect_refusal(holostep, ["--plan", take, "--glb", glb, "--take", PLAN], out, 2, take,
                       '"holostep.take/1"', "not a stepping plan", "swapped")
        plan = json.load(open(PLAN))
        for tag, edit, needle in [
            ("v2", lambda p: p.update(schema="holostep.plan/2"), "only major version 1"),
            ("noschema", lambda p: p.pop("schema"), 'no "schema"'),
            ("count", lambda p: p.update(step_count=2), "step_count: is 2 but there are 3 footprints"),
            ("foot", lambda p: p["footprints"][1].update(foot="middle"), "footprints[1].foot"),
            ("nan", lambda p: p["footprints"][0].update(x_m="NaN"), "footprints[0].x_m"),
            ("final", lambda p: p.pop("final"), "final: is missing"),
        ]:
            bad = json.loads(json.dumps(plan))
            edit(bad)
            path = os.path.join(work, f"{tag}.plan.json")
            json.dump(bad, open(path, "w"))
            expect_refusal(holostep, ["--plan", path, "--glb", glb], out, 2, path, needle)
        notjson = os.path.join(work, "garbage.plan.json")
        open(notjson, "w").write("{ not json")
        expect_refusal(holostep, ["--plan", notjson, "--glb", glb], out, 2, notjson, "is not JSON")

        # A take that is not holostep.take/1.
        expect_refusal(holostep, [*base, "--take", PLAN], out, 2, PLAN, "not an analysed take",
                       "swapped")

        # GLBs without what the page needs.
        def no_skin(doc):
            del doc["skins"]
            for n in doc["nodes"]:
                n.pop("skin", None)

        def unskinned_mesh(doc):
            for n in doc["nodes"]:
                n.pop("skin", None)

        def renamed_feet(doc):
            for n in doc["nodes"]:
                if n.get("name") in ("foot_l", "foot_r"):
                    n["name"] = "paw_" + n["name"][-1]

        for name, edit, needle in [
            ("no_skin.glb", no_skin, "has no skin"),
            ("unskinned.glb", unskinned_mesh, "no skinned mesh"),
            ("no_anim.glb", lambda d: d.pop("animations"), "has no animation"),
            ("no_feet.glb", renamed_feet, "no left/right foot joints"),
        ]:
            path = variant(work, name, edit, glb)
            expect_refusal(holostep, ["--plan", PLAN, "--glb", path], out, 2, path, needle)
        truncated = os.path.join(work, "truncated.glb")
        open(truncated, "wb").write(open(glb, "rb").read()[:-100])
        expect_refusal(holostep, ["--plan", PLAN, "--glb", truncated], out, 2, truncated, "truncated")
        expect_refusal(holostep, ["--plan", PLAN, "--glb", PLAN], out, 2, "not a glTF binary")

        # Obstacles (holostep.obstacles/1), read as the planner reads them.
        expect_refusal(holostep, [*base, "--obstacles", os.path.join(work, "nope.obstacles.json")],
                       out, 2, "nope.obstacles.json", "cannot open")
        bad_obstacles = os.path.join(work, "bowtie.obstacles.json")
        json.dump({"schema": "holostep.obstacles/1", "obstacles": [
            {"shape": "polygon", "vertices_m": [[0, 0], [2, 2], [2, 0], [0, 1]]}]},
            open(bad_obstacles, "w"))
        expect_refusal(holostep, [*base, "--obstacles", bad_obstacles], out, 2, bad_obstacles,
                       "obstacles[0].vertices_m", "edges cross")
        expect_refusal(holostep, [*base, "--obstacles", PLAN], out, 2, PLAN, "holostep.obstacles/1")

        # The joints can be named on the command line instead.
        renamed = variant(work, "paws.glb", renamed_feet, glb)
        vh.run([holostep, "preview", "--plan", PLAN, "--glb", renamed, "--left-foot", "paw_l",
                "--right-foot", "paw_r", "--out", os.path.join(work, "paws")])
        item = json.load(open(os.path.join(work, "paws", "preview.json")))["items"][0]
        assert item["foot_joints"] == {"left": "paw_l", "right": "paw_r"}, item

        # A folder that is not a preview is never replaced.
        precious = os.path.join(work, "precious")
        os.makedirs(precious)
        open(os.path.join(precious, "notes.txt"), "w").write("mine")
        proc = vh.run([holostep, "preview", *base, "--out", precious], expect=1)
        assert "not a HoloStep preview folder" in proc.stderr, proc.stderr
        assert os.listdir(precious) == ["notes.txt"], os.listdir(precious)

        # The staged viewer is missing, or lacks three.js.
        env = dict(os.environ, HOLOSTEP_VIEWER_DIR=os.path.join(work, "no-viewer"))
        expect_refusal(holostep, base, out, 1, "no-viewer", "HOLOSTEP_VIEWER_DIR", env=env)
        partial_viewer = os.path.join(work, "viewer-without-three")
        shutil.copytree(args.viewer, partial_viewer)
        shutil.rmtree(os.path.join(partial_viewer, "three"), ignore_errors=True)
        env = dict(os.environ, HOLOSTEP_VIEWER_DIR=partial_viewer)
        expect_refusal(holostep, base, out, 1, "three/build/three.module.js",
                       "scripts/install-node-deps.sh", env=env)

        # A good run: every listed file, the assets, the manifest; then replaced whole.
        vh.need_three(args.viewer)
        obstacles = os.path.join(work, "pole.obstacles.json")
        json.dump({"schema": "holostep.obstacles/1", "obstacles": [
            {"shape": "circle", "centre_m": [0.0, 0.3], "radius_m": 0.02}]}, open(obstacles, "w"))
        vh.run([holostep, "preview", *base, "--take", take, "--obstacles", obstacles, "--out", out])
        listed = [l for l in open(os.path.join(args.viewer, "files.txt")).read().split("\n") if l]
        for f in listed:
            assert os.path.isfile(os.path.join(out, f)), f"{f} not written"
        manifest = json.load(open(os.path.join(out, "preview.json")))
        assert manifest["schema"] == "holostep.preview/1", manifest
        item = manifest["items"][0]
        assert open(os.path.join(out, item["plan"]), "rb").read() == open(PLAN, "rb").read()
        assert open(os.path.join(out, item["take"]), "rb").read() == open(take, "rb").read()
        assert open(os.path.join(out, item["obstacles"]), "rb").read() == open(obstacles, "rb").read()
        assert item["foot_joints"] == {"left": "foot_l", "right": "foot_r"}, item
        open(os.path.join(out, "stale.txt"), "w").write("from before")
        vh.run([holostep, "preview", *base, "--out", out])
        assert not os.path.exists(os.path.join(out, "stale.txt")), "the earlier preview was merged into"
        assert json.load(open(os.path.join(out, "preview.json")))["items"][0]["take"] is None
        assert "obstacles" not in json.load(open(os.path.join(out, "preview.json")))["items"][0]
        assert sorted(os.listdir(os.path.dirname(out))) == ["preview"], os.listdir(os.path.dirname(out))
        print(f"good run: {len(listed)} viewer files + assets; a re-run replaced it whole")

        # A plan made without the pole on its way says so; the plan made among it does not.
        for among, noted in ((False, True), (True, False)):
            plan_path = os.path.join(work, f"ahead-{among}.plan.json")
            vh.run([holostep, "plan", "--to", "0,0.6,0", "--out", plan_path] +
                   (["--obstacles", obstacles] if among else []))
            proc = vh.run([holostep, "preview", "--plan", plan_path, "--glb", glb, "--obstacles",
                           obstacles, "--out", os.path.join(work, f"ahead-{among}")])
            said = "it was not planned among these obstacles" in proc.stdout
            assert said == noted, f"planned among the obstacles: {among}; note: {proc.stdout!r}"
        print("a plan through the pole is noted, the one round it is not")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--holostep", required=True)
    p.add_argument("--viewer", required=True)
    args = p.parse_args()
    vh.main(lambda: body(args))


if __name__ == "__main__":
    sys.exit(main())
