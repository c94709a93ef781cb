// CSharp.EveryEntryPoint: every entry point of the C ABI through the C# binding, in one process.
// Good input gives what the library computes (checked against independent values: forward
// kinematics of the locals against the model matrices, feet on their footprints, the same plan
// from a struct request and from its JSON); bad input gives an exception carrying the library's
// status and message, never a crash: null, disposed and destroyed handles, handles of another
// kind, bad struct sizes, NaN and infinite numbers, out-of-range values, too-small spans. A
// caller that forgets Dispose leaks nothing (finalizers; the library's live-handle count), a frame
// allocates nothing, and the Unity axis conversions keep the geometry.
//
//   mono EveryEntryPointTest.exe SOURCE_DIR SHARED_DATA_DIR
//
// The RiggedFigure parts need SHARED_DATA_DIR/gltf-rigged-figure/RiggedFigure.glb: skipped with a
// message when it is absent, a failure when HOLOSTEP_REQUIRE_SHARED_DATA=1.
using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;
using System.Threading;
using HoloStep;

static class EveryEntryPointTest {
  static int failures = 0, checks = 0;
  static string source_dir, data_dir;

  static void Expect(bool ok, string what) {
    ++checks;
    if (!ok) {
      ++failures;
      Console.Error.WriteLine("FAILED: " + what);
    }
  }

  // `call` throws HoloStepException with `status` and a message containing every `parts`.
  static void Refused(Action call, Status status, params string[] parts) {
    ++checks;
    string what = status + " [" + string.Join(" | ", parts) + "]";
    try {
      call();
      ++failures;
      Console.Error.WriteLine("FAILED: no exception, expected " + what);
    } catch (HoloStepException e) {
      bool ok = e.Status == status && e.StatusName == Library.StatusName(status) &&
                parts.All(p => e.Message.Contains(p));
      if (!ok) {
        ++failures;
        Console.Error.WriteLine("FAILED: expected " + what + ", got " + e.Status + ": " +
                                e.Message);
      }
    }
  }

  static void Throws<E>(Action call, string what, string contains = null)
      where E : Exception {
    ++checks;
    try {
      call();
      ++failures;
      Console.Error.WriteLine("FAILED: " + what + ": no " + typeof(E).Name);
    } catch (E e) {
      if (contains != null && !e.Message.Contains(contains)) {
        ++failures;
        Console.Error.WriteLine("FAILED: " + what + ": message '" + e.Message + "' lacks '" +
                                contains + "'");
      }
    } catch (Exception e) {
      ++failures;
      Console.Error.WriteLine("FAILED: " + what + ": " + e.GetType().Name + " instead of " +
                              typeof(E).Name + ": " + e.Message);
    }
  }

  static int Main(string[] args) {
    if (args.Length != 2) {
      Console.Error.WriteLine("usage: EveryEntryPointTest.exe SOURCE_DIR SHARED_DATA_DIR");
      return 2;
    }
    source_dir = args[0];
    data_dir = args[1];
    long live_at_start = Library.LiveHandleCount;
    var sections = new KeyValuePair<string, Action>[] {
      Section("library", LibraryCalls),
      Section("model", ModelCalls),
      Section("character", CharacterCalls),
      Section("rigged figure", RiggedFigure),
      Section("plan", PlanCalls),
      Section("agent", AgentCalls),
      Section("batch", BatchCalls),
      Section("destroyed handles", DestroyedHandles),
      Section("forgotten Dispose", Finalizers),
      Section("no allocation per frame", NoAllocationPerFrame),
      Section("unity axes", UnityAxesCalls),
    };
    foreach (KeyValuePair<string, Action> s in sections) {
      int before = failures;
      try {
        s.Value();
      } catch (Exception e) {
        ++failures;
        Console.Error.WriteLine("FAILED: " + s.Key + ": unexpected " + e);
      }
      Console.WriteLine((failures == before ? "ok    " : "FAILED") + " " + s.Key);
    }
    Expect(Library.LiveHandleCount == live_at_start, "every handle freed at the end (" +
                                                         Library.LiveHandleCount + " live, " +
                                                         live_at_start + " at the start)");
    Console.WriteLine(checks + " checks, " + failures + " failed");
    return failures == 0 ? 0 : 1;
  }

  static KeyValuePair<string, Action> Section(string name, Action a) {
    return new KeyValuePair<string, Action>(name, a);
  }

  static PlanRequest Request(float x_m, float y_m, float gamma_deg) {
    PlanRequest r = PlanRequest.Defaults();
    r.goal = new GroundPose(x_m, y_m, (float)(gamma_deg * (Math.PI / 180.0)));
    return r;
  }

  // ---- library ----

  static void LibraryCalls() {
    LibraryVersion v = Library.Version;
    Expect(v.abi == Library.BindingAbiVersion, "the library's ABI " + v.abi + " is the binding's");
    Expect(v.major == 0 && v.minor >= 1, "library version " + v);
    Expect(Library.LastError() == "", "a success clears the message");
    Expect(Library.StatusName(Status.Ok) == "ok", "status name ok");
    Expect(Library.StatusName(Status.NullPointer) == "null_pointer", "status name null_pointer");
    Expect(Library.StatusName(Status.PlanGoalTooFar) == "goal_too_far", "status name goal_too_far");
    Expect(Library.StatusName(Status.PlanBadRequestJson) == "bad_request_json", "bad_request_json");
    Expect(Library.StatusName((Status)(-7)) == "unknown", "an unknown status");
    foreach (Status s in Enum.GetValues(typeof(Status))) {
      Expect(Library.StatusName(s) != "unknown", "the library names " + s);
    }
    Expect(Library.LiveHandleCount >= 0, "live handle count");

    PlanRequest r = PlanRequest.Defaults();
    Expect(r.size == 96 && r.step_count == Limits.AutoStepCount && r.subject == Limits.Population &&
               r.body_height_m == 1.75f && r.has_start == 0 && r.starting_foot == FootOption.Auto,
           "PlanRequest.Defaults");
    Expect(r.start.left.x_m < 0 && r.start.right.x_m > 0,
           "the default start has the left foot left");
    CharacterOptions o = CharacterOptions.Defaults();
    Expect(o.size == 40 && o.metres_per_unit == 0 && o.skin == IntPtr.Zero,
           "CharacterOptions.Defaults");
    MotionSettings m = MotionSettings.Defaults();
    Expect(m.size == 52 && m.swing_height_bh > 0 && m.max_reach_fraction > 0,
           "MotionSettings.Defaults");

    // The JSON entry points.
    string plan = Library.PlanJson("{\"to\": [0.3, 0.2, 90], \"foot\": \"left\"}");
    Expect(plan.StartsWith("{\"schema\":\"holostep.plan/1\"") && plan.EndsWith("}\n"),
           "Library.PlanJson is a holostep.plan/1 line");
    Expect(plan.Contains("\"model_used\":true"), "Library.PlanJson plans with the built-in model");
    string rules = Library.PlanJsonWithRulesOnly("{\"to\": [0.3, 0.2, 90], \"foot\": \"left\"}");
    Expect(rules.Contains("\"model_used\":false"), "PlanJsonWithRulesOnly plans with the rules");
    byte[] utf8 = Encoding.UTF8.GetBytes("{\"to\": [0.3, 0.2, 90], \"foot\": \"left\"}");
    Expect(Encoding.UTF8.GetString(Library.PlanJsonUtf8(utf8)) == plan, "PlanJsonUtf8 = PlanJson");
    byte[] with_nul = utf8.Concat(new byte[] { 0 }).ToArray();
    Expect(Encoding.UTF8.GetString(Library.PlanJsonUtf8(with_nul)) == plan, "a final NUL is fine");
    Refused(() => Library.PlanJson(null), Status.NullPointer, "holostep_plan_json",
            "request_json: NULL");
    Refused(() => Library.PlanJsonUtf8(null), Status.NullPointer, "request_json: NULL");
    Refused(() => Library.PlanJson("{\"to\": [0.3,"), Status.PlanBadRequestJson, "not JSON");
    Refused(() => Library.PlanJson("{\"to\": [0.3, 0.2, 90], \"steps\": 99}"),
            Status.PlanBadRequestJson, "steps");
    Refused(() => Library.PlanJson("{\"to\": [1e999, 0, 0]}"), Status.PlanBadRequestJson, "1e999");
    Refused(() => Library.PlanJson("{\"to\": [5, 0, 0]}"), Status.PlanGoalTooFar, "goal_too_far");
    Refused(() => Library.PlanJsonWithRulesOnly("[]"), Status.PlanBadRequestJson,
            "holostep_model_plan_json");
    Throws<ArgumentException>(() => Library.PlanJson("{\"to\": [0.3, 0.2, 90]}\0junk"),
                              "a NUL inside a request string", "NUL");
    Throws<ArgumentException>(() => Library.PlanJsonUtf8(new byte[] { (byte)'{', 0, (byte)'}' }),
                              "a NUL inside request bytes", "offset 1");
    // A long answer through the retry: a plan longer than the first scratch buffer is not
    // possible with 16 footprints, so check the text contract on a known length instead.
    Expect(Library.PlanJson("{\"to\": [0.3, 0.2, 90], \"foot\": \"left\"}").Length == plan.Length,
           "the same answer twice");
  }

  // ---- model ----

  static void ModelCalls() {
    string path = Path.Combine(source_dir, "runtime/model/default_model.json");
    byte[] bytes = File.ReadAllBytes(path);
    string first_subject =
        Regex
            .Match(Encoding.UTF8.GetString(bytes),
                   "\"subjects\"\\s*:\\s*\\[\\s*\\{\\s*\"id\"\\s*:\\s*\"([^\"]+)\"")
            .Groups[1]
            .Value;
    const string request = "{\"to\": [0.2, 0.3, -100], \"seed\": 5, \"variability\": 1}";
    using (Model builtin = Model.LoadDefault()) using (Model file = Model.LoadFile(path)) using (
        Model memory = Model.LoadMemory(bytes, "default")) {
      int subjects = builtin.SubjectCount;
      Expect(subjects >= 1, "the built-in model has subjects (" + subjects + ")");
      Expect(file.SubjectCount == subjects && memory.SubjectCount == subjects,
             "file, memory and built-in: the same subjects");
      Expect(first_subject.Length > 0 && builtin.FindSubject(first_subject) == 0,
             "subject '" + first_subject + "' is index 0");
      string answer = builtin.PlanJson(request);
      Expect(answer == file.PlanJson(request) && answer == memory.PlanJson(request),
             "file, memory and built-in models plan alike");
      Expect(answer == Library.PlanJson(request),
             "Model.PlanJson of the built-in = Library.PlanJson");
      Expect(
          Encoding.UTF8.GetString(builtin.PlanJsonUtf8(Encoding.UTF8.GetBytes(request))) == answer,
          "Model.PlanJsonUtf8");
      Refused(() => builtin.FindSubject("no-such-subject"), Status.NotFound,
              "no subject 'no-such-subject'");
      Refused(() => builtin.FindSubject(null), Status.NullPointer, "id: NULL");
      Refused(() => builtin.PlanJson(null), Status.NullPointer, "request_json: NULL");
      Refused(() => builtin.PlanJson("{\"to\": [0, 0, 0], \"subject\": \"nobody\"}"),
              Status.PlanBadOption, "the model has no subject nobody");
    }
    Refused(() => Model.LoadFile(null), Status.NullPointer, "holostep_model_load_file",
            "path: NULL");
    Refused(() => Model.LoadFile("/nonexistent/model.json"), Status.IO,
            "/nonexistent/model.json: cannot be opened");
    string bad = Path.Combine(Path.GetTempPath(), "holostep-cs-" + Guid.NewGuid() + ".model.json");
    File.WriteAllText(bad, "{\"schema\": \"holostep.model/1\", \"population\": 3}");
    Refused(() => Model.LoadFile(bad), Status.BadData, bad);
    File.Delete(bad);
    byte[] junk = Encoding.UTF8.GetBytes("{\"schema\": nan}");
    Refused(() => Model.LoadMemory(junk, "my-buffer"), Status.BadData, "my-buffer");
    Refused(() => Model.LoadMemory(junk), Status.BadData, "<memory>");
    Refused(() => Model.LoadMemory(new byte[0], "empty"), Status.NullPointer, "data: NULL");
    Throws<ArgumentException>(() => Model.LoadFile("a\0b"), "a path with a NUL", "path");

    Model gone = Model.LoadDefault();
    gone.Dispose();
    gone.Dispose();  // twice is harmless (SafeHandle)
    Throws<ObjectDisposedException>(() => { int n = gone.SubjectCount; }, "a disposed model",
                                    "disposed");
    Throws<ObjectDisposedException>(() => gone.FindSubject("x"), "FindSubject on a disposed model");
    Throws<ObjectDisposedException>(() => gone.PlanJson("{}"), "PlanJson on a disposed model");
    Throws<ObjectDisposedException>(() => Plan.Create(gone, PlanRequest.Defaults()),
                                    "planning with a disposed model");
  }

  // ---- character ----

  // Column-major 4x4 of a TRS (glTF: M = T R S).
  static double[] Trs(JointTransform t) {
    double x = t.rotation.x, y = t.rotation.y, z = t.rotation.z, w = t.rotation.w;
    var m = new double[16];
    m[0] = (1 - 2 * (y * y + z * z)) * t.scale.x;
    m[1] = (2 * (x * y + z * w)) * t.scale.x;
    m[2] = (2 * (x * z - y * w)) * t.scale.x;
    m[4] = (2 * (x * y - z * w)) * t.scale.y;
    m[5] = (1 - 2 * (x * x + z * z)) * t.scale.y;
    m[6] = (2 * (y * z + x * w)) * t.scale.y;
    m[8] = (2 * (x * z + y * w)) * t.scale.z;
    m[9] = (2 * (y * z - x * w)) * t.scale.z;
    m[10] = (1 - 2 * (x * x + y * y)) * t.scale.z;
    m[12] = t.translation.x;
    m[13] = t.translation.y;
    m[14] = t.translation.z;
    m[15] = 1;
    return m;
  }

  static double[] Mul(double[] a, double[] b) {
    var m = new double[16];
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
        m[c * 4 + r] = s;
      }
    }
    return m;
  }

  // The largest difference between the library's model matrices and the product of its locals
  // down the hierarchy (parents come before children in neither file order nor here: recursion).
  static double ForwardKinematicsError(int[] parents, JointTransform[] locals, float[] models) {
    var world = new double [parents.Length][];
    Func<int, double[]> of = null;
    of = j => world[j] ??
              (world[j] = parents[j] < 0 ? Trs(locals[j]) : Mul(of(parents[j]), Trs(locals[j])));
    double worst = 0;
    for (int j = 0; j < parents.Length; ++j) {
      double[] m = of(j);
      for (int k = 0; k < 16; ++k) worst = Math.Max(worst, Math.Abs(m[k] - models[j * 16 + k]));
    }
    return worst;
  }

  static void CharacterCalls() {
    using (Character c = Character.LoadMannequin()) {
      CharacterInfo info = c.Info;
      int n = c.JointCount;
      Expect(n == 23 && info.joint_count == 23, "the mannequin has 23 joints (" + n + ")");
      Expect(info.rest_height_m > 1.7f && info.rest_height_m < 1.8f, "the mannequin is 1.75 m");
      var names = new string[n];
      for (int j = 0; j < n; ++j) {
        names[j] = c.JointName(j);
        Expect(c.FindJoint(names[j]) == j, "FindJoint(JointName(" + j + ")) = " + j);
      }
      Expect(names[info.pelvis] == "pelvis", "the pelvis is 'pelvis' (" + names[info.pelvis] + ")");
      Expect(names[info.legs.left.ankle] == "foot_l" && names[info.legs.right.ankle] == "foot_r",
             "ankles foot_l, foot_r (" + names[info.legs.left.ankle] + ")");
      Expect(info.legs[Foot.Left].hip == info.legs.left.hip && info.legs.left.toe >= 0,
             "legs indexer, toes present");
      int[] parents = c.Parents();
      Expect(parents.Length == n && parents.Count(p => p < 0) == 1 &&
                 parents.All(p => p >= -1 && p < n),
             "one root, parents in range");
      var locals = new JointTransform[n];
      var models = new float[n * Limits.MatrixFloats];
      c.RestPose(locals, models);
      double fk = ForwardKinematicsError(parents, locals, models);
      Expect(fk < 1e-5, "rest models are the product of the rest locals (" + fk + ")");
      Expect(models[info.legs.left.ankle * 16 + 13] > info.ground_height_m,
             "ankles above the ground");
      var only_locals = new JointTransform[n];
      c.RestPose(only_locals, Span<float>.Empty);
      Expect(only_locals.SequenceEqual(locals), "RestPose into locals alone");

      Refused(() => c.JointName(-1), Status.InvalidArgument, "index");
      Refused(() => c.JointName(n), Status.InvalidArgument, "index");
      Refused(() => c.FindJoint("no_such_joint"), Status.NotFound, "no_such_joint");
      Refused(() => c.FindJoint(null), Status.NullPointer, "name: NULL");
      Refused(() => c.Parents(new int[n - 1]), Status.BufferTooSmall, "holostep_character_parents");
      Refused(() => c.Parents(Span<int>.Empty), Status.BufferTooSmall, "capacity 0, 23 needed");
      Refused(() => c.RestPose(Span<JointTransform>.Empty, Span<float>.Empty), Status.NullPointer,
              "holostep_character_rest_pose");
      Refused(() => c.RestPose(new JointTransform[n - 1], Span<float>.Empty), Status.BufferTooSmall,
              "holostep_character_rest_pose");
      Refused(() => c.RestPose(Span<JointTransform>.Empty, new float[16 * n - 1]),
              Status.BufferTooSmall, "holostep_character_rest_pose");
    }
    Refused(() => Character.LoadFile(null), Status.NullPointer, "path: NULL");
    Refused(() => Character.LoadFile("/nonexistent/a.glb"), Status.IO,
            "/nonexistent/a.glb: cannot be opened");
    Refused(
        () => Character.LoadFile("a.glb", new CharacterLoadOptions { MetresPerUnit = float.NaN }),
        Status.NonFinite, "options->metres_per_unit: not a finite number (nan)");
    Refused(() => Character.LoadFile(
                "a.glb", new CharacterLoadOptions { MetresPerUnit = float.PositiveInfinity }),
            Status.NonFinite, "metres_per_unit");
    Refused(
        () => Character.LoadFile("a.glb", new CharacterLoadOptions { RigMapJson = "{not json" }),
        Status.BadData, "options->rig_map_json");
    byte[] junk = Encoding.ASCII.GetBytes("glTF\x02\0\0\0garbage");
    Refused(() => Character.LoadMemory(junk, "junk.glb"), Status.BadData, "junk.glb");
    Refused(() => Character.LoadMemory(junk, "junk.glb", new CharacterLoadOptions()),
            Status.BadData, "junk.glb");
    Refused(() => Character.LoadMemory(new byte[0], "empty.glb"), Status.NullPointer, "data: NULL");
    Throws<ArgumentException>(
        () => Character.LoadFile("a.glb", new CharacterLoadOptions { Skin = "a\0" }),
        "a skin name with a NUL", "Skin");

    Character gone = Character.LoadMannequin();
    gone.Dispose();
    Throws<ObjectDisposedException>(() => { CharacterInfo i = gone.Info; },
                                    "Info of a disposed character");
    Throws<ObjectDisposedException>(() => { int j = gone.JointCount; }, "JointCount, disposed");
    Throws<ObjectDisposedException>(() => gone.JointName(0), "JointName, disposed");
    Throws<ObjectDisposedException>(() => gone.FindJoint("pelvis"), "FindJoint, disposed");
    Throws<ObjectDisposedException>(() => gone.Parents(), "Parents, disposed");
    Throws<ObjectDisposedException>(() => gone.RestPose(new JointTransform[23], Span<float>.Empty),
                                    "RestPose, disposed");
  }

  static string RiggedFigurePath() {
    string path = Path.Combine(data_dir, "gltf-rigged-figure/RiggedFigure.glb");
    if (File.Exists(path)) return path;
    if (Environment.GetEnvironmentVariable("HOLOSTEP_REQUIRE_SHARED_DATA") == "1") {
      Expect(false, "missing shared data file " + path + " (HOLOSTEP_REQUIRE_SHARED_DATA=1)");
    } else {
      Console.WriteLine("skip: shared data not present: " + path +
                        " (place ../shared/data beside the project to run this part)");
    }
    return null;
  }

  // Khronos's Rigged Figure (../shared/data/gltf-rigged-figure/SOURCE.md): 19 joints, legs
  // leg_joint_{L,R}_{1,2,3}, toes leg_joint_*_5; from a file, from memory, and with a rig map.
  static void RiggedFigure() {
    string path = RiggedFigurePath();
    if (path == null) return;
    const string map = "{\"schema\": \"holostep.rig-map/1\", \"pelvis\": \"torso_joint_1\"," +
                       " \"left\": {\"hip\": \"leg_joint_L_1\", \"knee\": \"leg_joint_L_2\"," +
                       " \"ankle\": \"leg_joint_L_3\", \"toe\": \"leg_joint_L_5\"}," +
                       " \"right\": {\"hip\": \"leg_joint_R_1\", \"knee\": \"leg_joint_R_2\"," +
                       " \"ankle\": \"leg_joint_R_3\", \"toe\": \"leg_joint_R_5\"}}";
    using (Character file = Character.LoadFile(path)) using (
        Character memory = Character.LoadMemory(
            File.ReadAllBytes(path),
            "RiggedFigure.glb")) using (Character mapped =
                                            Character.LoadFile(
                                                path,
                                                new CharacterLoadOptions {
                                                  RigMapJson = map
                                                })) using (Character scaled =
                                                               Character.LoadFile(
                                                                   path, new CharacterLoadOptions {
                                                                     MetresPerUnit = 1.0f
                                                                   })) {
      CharacterInfo a = file.Info, b = memory.Info, c = mapped.Info;
      Expect(a.joint_count == 19, "RiggedFigure has 19 joints (" + a.joint_count + ")");
      Expect(file.JointName(a.legs.left.ankle) == "leg_joint_L_3" &&
                 file.JointName(a.legs.right.toe) == "leg_joint_R_5" &&
                 file.JointName(a.pelvis) == "torso_joint_1",
             "RiggedFigure's legs and pelvis by name");
      Expect(a.legs.Equals(b.legs) && a.legs.Equals(c.legs) && a.pelvis == c.pelvis,
             "file, memory and rig map find the same legs");
      Expect(file.Parents().SequenceEqual(memory.Parents()), "file and memory: the same hierarchy");
      Expect(Math.Abs(a.rest_height_m - 1.45f) < 0.1f, "1.45 m tall (" + a.rest_height_m + ")");
      Expect(Math.Abs(scaled.Info.rest_height_m - a.rest_height_m) < 1e-4f, "metres per unit 1");
      // The rig animates: a plan sized to it drives its feet to their last footprints.
      PlanRequest r = PlanRequest.Defaults();
      r.body_height_m = a.rest_height_m;
      r.goal = new GroundPose(0.15f, 0.1f, 1.2f);
      using (Plan plan = Plan.Create(null, r)) using (Agent agent = Agent.Create(memory, plan)) {
        FeetOnLastFootprints(agent, plan, 2e-3f, "RiggedFigure");
      }
    }
  }

  // ---- plan ----

  static void PlanCalls() {
    using (Model model = Model.LoadDefault()) {
      PlanRequest r = Request(0.3f, 0.2f, 90);
      r.starting_foot = FootOption.Left;
      using (Plan plan = Plan.Create(model, r)) {
        PlanInfo info = plan.Info;
        Expect(info.size == 216 && info.model_used == 1 && info.starting_foot == Foot.Left,
               "plan info: the model's plan, left foot first");
        Expect(info.step_count == info.footprint_count && info.step_count >= 2, "step count");
        double p = 0;
        for (int i = 0; i < StepCountProbabilities.Length; ++i) p += info.p_step_count[i];
        Expect(Math.Abs(p - 1) < 1e-4, "P(step count) sums to 1 (" + p + ")");
        Expect(Math.Abs(info.p_strategy[Strategy.LineOfSight] +
                        info.p_strategy[Strategy.ShortestPath] + info.p_strategy[Strategy.Other] -
                        1) < 1e-4,
               "P(strategy) sums to 1");
        Expect(info.p_left > 0 && info.p_left < 1 && info.duration_s > 0.5f, "P(left), duration");
        Expect(Math.Abs(info.final_pose.pelvis.x_m - 0.3f) < 1e-4f &&
                   Math.Abs(info.final_pose.pelvis.heading_rad - r.goal.heading_rad) < 1e-4f,
               "the plan ends at the goal");
        Footprint[] fps = plan.Footprints();
        Expect(fps.Length == info.footprint_count && fps[0].foot == Foot.Left,
               "footprints, left first");
        Expect(fps.Zip(fps.Skip(1), (x, y) => y.lift_s >= x.lift_s).All(ok => ok),
               "footprints in order");
        var exact = new Footprint[fps.Length];
        Expect(plan.Footprints(exact) == fps.Length && exact.SequenceEqual(fps),
               "Footprints(span)");
        Refused(() => plan.Footprints(new Footprint[fps.Length - 1]), Status.BufferTooSmall,
                "holostep_plan_footprints");
        Refused(() => plan.Footprints(Span<Footprint>.Empty), Status.BufferTooSmall);
        Expect(plan.Overrides().Length == info.override_count && info.override_count == 0,
               "no overrides");
        GroundPose start = plan.PelvisAt(0);
        GroundPose end = plan.PelvisAt(info.duration_s + 1);
        Expect(start.x_m == info.start.pelvis.x_m && start.y_m == info.start.pelvis.y_m,
               "PelvisAt(0) is the start");
        Expect(Math.Abs(end.x_m - 0.3f) < 1e-4f && Math.Abs(end.y_m - 0.2f) < 1e-4f,
               "PelvisAt(after the end) is the goal");
        Refused(() => plan.PelvisAt(float.NaN), Status.NonFinite, "holostep_plan_pelvis_at",
                "t_s: not a finite number (nan)");
        Refused(() => plan.PelvisAt(float.NegativeInfinity), Status.NonFinite, "t_s");

        // The same request as JSON gives the same plan, and the JSON reads back as the plan.
        string json = plan.ToJson();
        Expect(json == Library.PlanJson("{\"to\": [0.3, 0.2, 90], \"foot\": \"left\"}"),
               "Plan.ToJson = Library.PlanJson of the same request");
        Expect(Encoding.UTF8.GetString(plan.ToJsonUtf8()) == json, "ToJsonUtf8");
        using (Plan back = Plan.FromJson(json)) {
          // The file's numbers are rounded (7 significant digits): the same JSON, footprints
          // within that rounding.
          Footprint[] read = back.Footprints();
          Expect(back.ToJson() == json && read.Length == fps.Length &&
                     read.Zip(fps,
                              (x, y) => x.foot == y.foot && x.kind == y.kind &&
                                        Math.Abs(x.pose.x_m - y.pose.x_m) < 1e-5f &&
                                        Math.Abs(x.pose.heading_rad - y.pose.heading_rad) < 1e-5f &&
                                        Math.Abs(x.land_s - y.land_s) < 1e-5f)
                         .All(ok => ok),
                 "Plan.FromJson(ToJson()) is the plan");
        }
      }
      // Overrides: one step cannot turn 90 degrees.
      PlanRequest one = Request(0.3f, 0.2f, 90);
      one.step_count = 1;
      using (Plan raised = Plan.Create(model, one)) {
        PlanOverride[] o = raised.Overrides();
        Expect(o.Length == raised.Info.override_count && o.Length == 1 &&
                   o[0].what == OverrideKind.StepCountRaised && o[0].requested == 1 &&
                   o[0].used == raised.Info.step_count && o[0].Limit == "alternation",
               "a raised step count is an override naming its limit (" +
                   (o.Length > 0 ? o[0].Limit : "none") + ")");
        Refused(() => raised.Overrides(Span<PlanOverride>.Empty), Status.BufferTooSmall,
                "holostep_plan_overrides");
      }
      using (Plan rules = Plan.Create(null, Request(0.3f, 0.2f, 90))) {
        Expect(rules.Info.model_used == 0, "a null model plans with the rules alone");
      }
      // Bad requests.
      Refused(() => Plan.Create(model, new PlanRequest()), Status.BadSize, "request->size is 0",
              "set size = sizeof(holostep_plan_request)");
      PlanRequest bad = Request(float.NaN, 0, 0);
      Refused(() => Plan.Create(model, bad), Status.NonFinite, "goal");
      bad = Request(0.3f, 0.2f, 0);
      bad.body_height_m = float.PositiveInfinity;
      Refused(() => Plan.Create(model, bad), Status.NonFinite, "body_height_m");
      bad = Request(0.3f, 0.2f, 0);
      bad.variability = float.NaN;
      Refused(() => Plan.Create(model, bad), Status.NonFinite, "variability");
      bad = Request(0.3f, 0.2f, 0);
      bad.has_start = 1;
      bad.start.left.y_m = float.NaN;
      Refused(() => Plan.Create(model, bad), Status.NonFinite, "start");
      bad = Request(0.3f, 0.2f, 0);
      bad.step_count = 99;
      Refused(() => Plan.Create(model, bad), Status.InvalidArgument, "step_count");
      bad = Request(0.3f, 0.2f, 0);
      bad.strategy = (StrategyOption)7;
      Refused(() => Plan.Create(model, bad), Status.InvalidArgument, "strategy");
      bad = Request(0.3f, 0.2f, 0);
      bad.subject = 1000;
      Refused(() => Plan.Create(model, bad), Status.PlanBadOption, "subject");
      Refused(() => Plan.Create(model, Request(5, 0, 0)), Status.PlanGoalTooFar, "goal_too_far",
              "locomotion");
      bad = Request(0.3f, 0.2f, 0);
      bad.body_height_m = -1;
      Refused(() => Plan.Create(model, bad), Status.PlanBodyHeightNotPositive, "body_height");
      bad = Request(0.3f, 0.2f, 0);
      bad.has_start = 1;
      bad.start.left.x_m = 0.2f;  // the left foot on the right one
      Refused(() => Plan.Create(model, bad), Status.PlanFeetOverlapping, "the feet overlap");
      bad.start.left.x_m = 0.5f;  // the left foot right of the right one
      Refused(() => Plan.Create(model, bad), Status.PlanFeetCrossed, "holostep_plan_create");

      // Among obstacles: a pole on the way 0.8 m ahead and a box beside it.
      PlanRequest ahead = Request(0.0f, 0.8f, 0);
      Obstacle[] scene = { Obstacle.Circle(0.0f, 0.4f, 0.02f),
                           Obstacle.Polygon(new PolygonVertex(0.35f, 0.3f),
                                            new PolygonVertex(0.55f, 0.3f),
                                            new PolygonVertex(0.55f, 0.5f),
                                            new PolygonVertex(0.35f, 0.5f)) };
      using (Plan clear = Plan.CreateAmongObstacles(model, ahead, scene)) {
        const string json =
            "{\"to\": [0, 0.8, 0], \"obstacles\": [{\"shape\": \"circle\", \"centre_m\": [0, 0.4], " +
            "\"radius_m\": 0.02}, {\"shape\": \"polygon\", \"vertices_m\": [[0.35, 0.3], [0.55, 0.3], " +
            "[0.55, 0.5], [0.35, 0.5]]}]}";
        Expect(clear.ToJson() == Library.PlanJson(json),
               "Plan.CreateAmongObstacles is holostep_plan_json's plan for the same obstacles");
        Expect(clear.Overrides().Any(o => o.what == OverrideKind.ObstacleDetour && o.used > 0 &&
                                          o.Limit.StartsWith("obstacles[")),
               "the plan led round the pole says so");
      }
      using (Plan none = Plan.CreateAmongObstacles(model, ahead, ReadOnlySpan<Obstacle>.Empty))
      using (Plan plain = Plan.Create(model, ahead)) {
        Expect(none.ToJson() == plain.ToJson(), "no obstacles: the empty floor's plan");
      }
      Obstacle[] far = { Obstacle.Circle(0.0f, 0.4f, float.NaN) };
      Refused(() => Plan.CreateAmongObstacles(model, ahead, far), Status.NonFinite,
              "obstacles[0].radius_m");
      far[0] = Obstacle.Circle(0.0f, 0.8f, 0.05f);  // on the goal
      Refused(() => Plan.CreateAmongObstacles(model, ahead, far), Status.PlanNoClearPlan,
              "obstacles[0].pelvis");
      far[0] = Obstacle.Circle(0.0f, 0.0f, 0.05f);  // on the start
      Refused(() => Plan.CreateAmongObstacles(model, ahead, far), Status.PlanStartInObstacle,
              "obstacles[0]");
      far[0] = Obstacle.Circle(1.0f, 1.0f, -1.0f);
      Refused(() => Plan.CreateAmongObstacles(model, ahead, far), Status.PlanBadObstacle,
              "obstacles[0].radius_m");
      Refused(() => Plan.CreateAmongObstacles(model, ahead, new Obstacle[Limits.MaxObstacles + 1]),
              Status.InvalidArgument, "obstacle_count: 17");
    }
    Refused(() => Plan.FromJson(null), Status.NullPointer, "plan_json: NULL");
    Refused(() => Plan.FromJson("{"), Status.BadData, "holostep_plan_from_json");
    Refused(() => Plan.FromJson("{\"schema\": \"holostep.plan/9\"}"), Status.BadData, "schema");

    Plan gone = Plan.Create(null, Request(0.3f, 0.2f, 0));
    gone.Dispose();
    Throws<ObjectDisposedException>(() => { PlanInfo i = gone.Info; }, "Info of a disposed plan");
    Throws<ObjectDisposedException>(() => gone.Footprints(), "Footprints, disposed");
    Throws<ObjectDisposedException>(() => gone.Overrides(), "Overrides, disposed");
    Throws<ObjectDisposedException>(() => gone.PelvisAt(0), "PelvisAt, disposed");
    Throws<ObjectDisposedException>(() => gone.ToJson(), "ToJson, disposed");
  }

  // ---- agent ----

  // At the end of the plan each foot stands on its last footprint (or its start).
  static void FeetOnLastFootprints(Agent agent, Plan plan, float tolerance_m, string what) {
    PlanInfo info = plan.Info;
    Footprint[] fps = plan.Footprints();
    AgentState s = agent.State(agent.Duration);
    Expect(s.finished == 1 && s.footprints_landed == fps.Length && s.swinging_footprint == -1,
           what + ": finished at the end");
    foreach (Foot f in new[] { Foot.Left, Foot.Right }) {
      GroundPose last = f == Foot.Left ? info.start.left : info.start.right;
      foreach (Footprint fp in fps) {
        if (fp.foot == f) last = fp.pose;
      }
      FootState fs = s.feet[f];
      Expect(fs.in_stance == 1 && Math.Abs(fs.pose.x_m - last.x_m) < tolerance_m &&
                 Math.Abs(fs.pose.y_m - last.y_m) < tolerance_m,
             what + ": the " + f + " foot ends on its last footprint");
    }
  }

  static void AgentCalls() {
    using (Model model = Model.LoadDefault()) using (Character c = Character.LoadMannequin()) {
      int n = c.JointCount;
      int[] parents = c.Parents();
      Agent agent;
      PlanInfo info;
      using (Plan plan = Plan.Create(model, Request(0.3f, 0.2f, 90))) {
        info = plan.Info;
        agent = Agent.Create(c, plan);
        FeetOnLastFootprints(agent, plan, 1e-3f, "mannequin");
        Expect(agent.Footprints().SequenceEqual(plan.Footprints()),
               "the agent's footprints are the plan's");
      }
      using (agent) {
        // The plan is disposed: the agent has its copy.
        Expect(agent.Duration == info.duration_s, "the agent's duration is the plan's");
        Expect(agent.JointCount == n, "the agent's joint count is the character's");
        var locals = new JointTransform[n];
        var models = new float[n * 16];
        var only = new float[n * 16];
        float[] ts = { 0, info.duration_s * 0.37f, info.duration_s * 0.71f, info.duration_s };
        foreach (float t in ts) {
          agent.Evaluate(t, locals, models);
          double fk = ForwardKinematicsError(parents, locals, models);
          Expect(fk < 1e-5, "models = product of locals at t = " + t + " (" + fk + ")");
          agent.Evaluate(t, Span<JointTransform>.Empty, only);
          Expect(only.SequenceEqual(models), "models alone = models with locals at " + t);
          AgentState s = agent.State(t);
          int ankle = c.Info.legs.left.ankle;
          Expect(s.feet.left.ankle_m.x == models[ankle * 16 + 12] &&
                     s.feet.left.ankle_m.y == models[ankle * 16 + 13],
                 "State's ankle is the pose's at " + t);
        }
        agent.Evaluate(-5, locals, models);
        var at0 = new float[n * 16];
        agent.Evaluate(0, Span<JointTransform>.Empty, at0);
        Expect(at0.SequenceEqual(models), "a time before the start is clamped to 0");
        Expect(agent.State(info.duration_s * 0.5f).swinging_footprint >= -1, "State mid-plan");
        Refused(() => agent.Evaluate(float.NaN, locals, models), Status.NonFinite,
                "holostep_agent_evaluate: t_s: not a finite number (nan)");
        Refused(() => agent.Evaluate(float.PositiveInfinity, locals, models), Status.NonFinite,
                "t_s");
        Refused(() => agent.Evaluate(0, Span<JointTransform>.Empty, Span<float>.Empty),
                Status.NullPointer, "holostep_agent_evaluate");
        Refused(() => agent.Evaluate(0, new JointTransform[n - 1], Span<float>.Empty),
                Status.BufferTooSmall, "holostep_agent_evaluate");
        Refused(() => agent.Evaluate(0, locals, new float[16 * (n - 1)]), Status.BufferTooSmall);
        Refused(() => agent.State(float.NaN), Status.NonFinite, "holostep_agent_state_get", "t_s");
        Refused(() => agent.Footprints(new Footprint[1]), Status.BufferTooSmall,
                "holostep_agent_footprints");
      }
      Throws<ObjectDisposedException>(
          () => agent.Evaluate(0, new JointTransform[n], Span<float>.Empty),
          "Evaluate on a disposed agent", "disposed");
      Throws<ObjectDisposedException>(() => { float d = agent.Duration; }, "Duration, disposed");
      Throws<ObjectDisposedException>(() => { int j = agent.JointCount; }, "JointCount, disposed");
      Throws<ObjectDisposedException>(() => agent.State(0), "State, disposed");
      Throws<ObjectDisposedException>(() => agent.Footprints(), "Footprints, disposed");

      // Creation: null arguments, bad settings, disposed arguments.
      using (Plan plan = Plan.Create(model, Request(0.3f, 0.2f, 0))) {
        Refused(() => Agent.Create(null, plan), Status.NullPointer, "holostep_agent_create",
                "character: NULL");
        Refused(() => Agent.Create(c, null), Status.NullPointer, "plan: NULL");
        Refused(() => Agent.Create(c, plan, new MotionSettings()), Status.BadSize,
                "settings->size is 0");
        MotionSettings s = MotionSettings.Defaults();
        s.swing_height_bh = float.NaN;
        Refused(() => Agent.Create(c, plan, s), Status.NonFinite, "swing_height_bh");
        s = MotionSettings.Defaults();
        s.swing_height_bh *= 1.5f;
        using (Agent high = Agent.Create(c, plan, s)) using (
            Agent normal = Agent.Create(c, plan, MotionSettings.Defaults())) {
          Expect(SwingApex(high, c) > SwingApex(normal, c) + 0.005f,
                 "a higher swing_height_bh lifts the foot higher (" + SwingApex(high, c) + " vs " +
                     SwingApex(normal, c) + ")");
        }
        Plan gone = Plan.Create(model, Request(0.3f, 0.2f, 0));
        gone.Dispose();
        Throws<ObjectDisposedException>(() => Agent.Create(c, gone), "an agent of a disposed plan");
        Character gone_c = Character.LoadMannequin();
        // The agent keeps its character alive in the library: dispose the character first.
        using (Agent keeps = Agent.Create(gone_c, plan)) {
          gone_c.Dispose();
          var locals = new JointTransform[n];
          keeps.Evaluate(0.5f, locals, Span<float>.Empty);
          Expect(locals[0].rotation.w != 0 || locals[0].rotation.x != 0,
                 "an agent outlives its character");
        }
        Throws<ObjectDisposedException>(() => Agent.Create(gone_c, plan),
                                        "an agent of a disposed character");
      }
    }
  }

  // The highest the left ankle gets over the plan (model-space y).
  static float SwingApex(Agent a, Character c) {
    int ankle = c.Info.legs.left.ankle;
    var models = new float[a.JointCount * 16];
    float best = float.MinValue;
    for (int k = 0; k <= 100; ++k) {
      a.Evaluate(a.Duration * k / 100, Span<JointTransform>.Empty, models);
      best = Math.Max(best, models[ankle * 16 + 13]);
    }
    return best;
  }

  static void BatchCalls() {
    using (Model model = Model.LoadDefault()) using (
        Character c = Character.LoadMannequin()) using (Character other =
                                                            Character.LoadMannequin()) {
      int n = c.JointCount;
      float[][] goals = { new[] { 0.3f, 0.2f, 90f }, new[] { 0.5f, 0f, 0f },
                          new[] { -0.2f, -0.3f, -45f } };
      var agents = new Agent[goals.Length];
      for (int i = 0; i < goals.Length; ++i) {
        using (Plan p = Plan.Create(model, Request(goals[i][0], goals[i][1], goals[i][2]))) {
          agents[i] = Agent.Create(c, p);
        }
      }
      var times = agents.Select(a => a.Duration * 0.4f).ToArray();
      foreach (int threads in new[] { 1, 2, 0 }) {
        var locals = new JointTransform[agents.Length * n];
        var models = new float[agents.Length * n * 16];
        Agent.EvaluateBatch(agents, times, locals, models, threads);
        bool same = true;
        var one_l = new JointTransform[n];
        var one_m = new float[n * 16];
        for (int i = 0; i < agents.Length; ++i) {
          agents[i].Evaluate(times[i], one_l, one_m);
          same &= one_l.SequenceEqual(locals.Skip(i * n).Take(n)) &&
                  one_m.SequenceEqual(models.Skip(i * n * 16).Take(n * 16));
        }
        Expect(same, "a batch on " + threads + " thread(s) poses as one-by-one calls");
      }
      var m = new float[agents.Length * n * 16];
      Throws<ArgumentException>(
          () => Agent.EvaluateBatch(agents, new float[2], Span<JointTransform>.Empty, m),
          "fewer times than agents", "2 times for 3 agents");
      Refused(() => Agent.EvaluateBatch(agents, new[] { 0f, float.NaN, 0f },
                                        Span<JointTransform>.Empty, m),
              Status.NonFinite, "holostep_agents_evaluate", "times_s[1]");
      Refused(() => Agent.EvaluateBatch(new[] { agents[0], null, agents[2] }, times,
                                        Span<JointTransform>.Empty, m),
              Status.NullPointer, "agents[1]");
      Refused(() => Agent.EvaluateBatch(null, times, Span<JointTransform>.Empty, m),
              Status.NullPointer, "agents: NULL");
      Refused(() => Agent.EvaluateBatch(agents, ReadOnlySpan<float>.Empty,
                                        Span<JointTransform>.Empty, m),
              Status.NullPointer, "times_s: NULL");
      Refused(
          () => Agent.EvaluateBatch(agents, times, Span<JointTransform>.Empty, new float[16 * n]),
          Status.BufferTooSmall, "holostep_agents_evaluate");
      Refused(() => Agent.EvaluateBatch(agents, times, Span<JointTransform>.Empty, m, 999),
              Status.InvalidArgument, "thread_count");
      using (Plan p = Plan.Create(model, Request(0.3f, 0.2f, 0))) using (
          Agent stranger = Agent.Create(other, p)) {
        Refused(() => Agent.EvaluateBatch(new[] { agents[0], stranger }, new[] { 0f, 0f },
                                          Span<JointTransform>.Empty, m),
                Status.InvalidArgument, "holostep_agents_evaluate");
      }
      // A disposed agent in the batch: nothing is called, the others are released again.
      Agent gone;
      using (Plan p = Plan.Create(model, Request(0.3f, 0.2f, 0))) gone = Agent.Create(c, p);
      gone.Dispose();
      long live = Library.LiveHandleCount;
      Throws<ObjectDisposedException>(
          () => Agent.EvaluateBatch(new[] { agents[0], gone, agents[1] }, times,
                                    Span<JointTransform>.Empty, m),
          "a disposed agent in a batch");
      foreach (Agent a in agents) a.Dispose();
      Expect(Library.LiveHandleCount == live - agents.Length,
             "the batch's references were released: disposing frees at once");
    }
  }

  // ---- handles destroyed behind the binding's back, and of another kind ----

  static void DestroyedHandles() {
    Model model = Model.LoadDefault();
    Character c = Character.LoadMannequin();
    Plan plan = Plan.Create(model, Request(0.3f, 0.2f, 0));
    Agent agent = Agent.Create(c, plan);
    // A handle of another kind given to a raw entry point.
    int count;
    Expect(NativeMethods.holostep_model_subject_count(plan.DangerousGetHandle(), out count) ==
                   (int)Status.InvalidHandle &&
               Library.LastError().Contains("a holostep_plan handle, not a holostep_model"),
           "a plan handle where a model is expected: " + Library.LastError());
    Expect(NativeMethods.holostep_model_subject_count((IntPtr)0x7fff0000, out count) ==
                   (int)Status.InvalidHandle &&
               Library.LastError().Contains("not a handle of this library"),
           "a value the library never issued: " + Library.LastError());
    Expect(NativeMethods.holostep_model_destroy(IntPtr.Zero) == (int)Status.NullPointer,
           "destroying NULL");

    Expect(NativeMethods.holostep_agent_destroy(agent.DangerousGetHandle()) == 0,
           "raw agent destroy");
    Expect(NativeMethods.holostep_plan_destroy(plan.DangerousGetHandle()) == 0, "raw plan destroy");
    Expect(NativeMethods.holostep_character_destroy(c.DangerousGetHandle()) == 0,
           "raw character destroy");
    Expect(NativeMethods.holostep_model_destroy(model.DangerousGetHandle()) == 0,
           "raw model destroy");
    Refused(() => { int n = model.SubjectCount; }, Status.InvalidHandle,
            "holostep_model_subject_count", "destroyed");
    Refused(() => { CharacterInfo i = c.Info; }, Status.InvalidHandle, "character", "destroyed");
    Refused(() => c.JointName(0), Status.InvalidHandle, "destroyed");
    Refused(() => { PlanInfo i = plan.Info; }, Status.InvalidHandle, "plan", "destroyed");
    Refused(() => plan.ToJson(), Status.InvalidHandle, "destroyed");
    Refused(() => agent.Evaluate(0, new JointTransform[23], Span<float>.Empty),
            Status.InvalidHandle, "agent", "destroyed");
    Refused(() => Agent.EvaluateBatch(new[] { agent }, new[] { 0f }, new JointTransform[23],
                                      Span<float>.Empty),
            Status.InvalidHandle, "agents[0]");
    using (Plan fresh = Plan.Create(null, Request(0.3f, 0.2f, 0))) {
      Refused(() => Agent.Create(c, fresh), Status.InvalidHandle, "character");
    }
    Refused(() => Plan.Create(model, Request(0.3f, 0.2f, 0)), Status.InvalidHandle, "model");
    // Disposing them now: the library refuses the second destroy; nothing throws, nothing leaks.
    agent.Dispose();
    plan.Dispose();
    c.Dispose();
    model.Dispose();
    Expect(Library.LastError().Contains("destroyed"),
           "the binding's destroy was refused as destroyed");
  }

  // ---- a caller that forgets Dispose ----

  static void Finalizers() {
    // What earlier sections dropped (objects made inside a refused call) is finalized first.
    GC.Collect();
    GC.WaitForPendingFinalizers();
    long before = Library.LiveHandleCount;
    // Made and dropped on a thread that ends, so that no reference stays on this stack for Mono's
    // conservative stack scan.
    var t = new Thread(() => {
      for (int i = 0; i < 3; ++i) {
        Model m = Model.LoadDefault();
    Character c = Character.LoadMannequin();
    Plan p = Plan.Create(m, Request(0.3f, 0.2f, 30 * i));
    Agent a = Agent.Create(c, p);
    a.Evaluate(0.5f, new JointTransform[23], Span<float>.Empty);
  }
});
t.Start();
t.Join();
long made = Library.LiveHandleCount - before;
Expect(made == 12, "12 handles made and not disposed (" + made + ")");
for (int round = 0; round < 5 && Library.LiveHandleCount != before; ++round) {
  GC.Collect();
  GC.WaitForPendingFinalizers();
}
Expect(Library.LiveHandleCount == before, "the finalizers freed what was not disposed (" +
                                              (Library.LiveHandleCount - before) + " left)");
}

// ---- per frame ----

static void NoAllocationPerFrame() {
  using (Model model = Model.LoadDefault()) using (Character c = Character.LoadMannequin()) using (
      Plan plan = Plan.Create(
          model, Request(0.3f, 0.2f,
                         90))) using (Agent agent =
                                          Agent.Create(c, plan)) using (Agent second =
                                                                            Agent.Create(c, plan)) {
    var locals = new JointTransform[c.JointCount * 2];
    var models = new float[c.JointCount * 2 * 16];
    var batch = new[] { agent, second };
    var times = new float[2];
    agent.Evaluate(0, locals, models);  // the first call of a thread may allocate (native)
    Agent.EvaluateBatch(batch, times, locals, models);
    long before = GC.GetAllocatedBytesForCurrentThread();
    for (int k = 0; k < 200; ++k) {
      float t = k / 60.0f;
      agent.Evaluate(t, locals, models);
      times[0] = t;
      times[1] = t * 0.5f;
      Agent.EvaluateBatch(batch, times, locals, models);
    }
    long bytes = GC.GetAllocatedBytesForCurrentThread() - before;
    Expect(bytes == 0,
           "200 frames of Evaluate and EvaluateBatch allocate " + bytes + " managed bytes");
  }
}

// ---- Unity axes ----

static Vec3 Rotate(Quat q, Vec3 v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  double ux = q.x, uy = q.y, uz = q.z, w = q.w;
  double cx = uy * v.z - uz * v.y, cy = uz * v.x - ux * v.z, cz = ux * v.y - uy * v.x;
  double dx = uy * cz - uz * cy, dy = uz * cx - ux * cz, dz = ux * cy - uy * cx;
  return new Vec3((float)(v.x + 2 * (w * cx + dx)), (float)(v.y + 2 * (w * cy + dy)),
                  (float)(v.z + 2 * (w * cz + dz)));
}

static double Distance(Vec3 a, Vec3 b) {
  return Math.Sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

static double AngleDifferenceDeg(double a, double b) {
  double d = (a - b) % 360.0;
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return Math.Abs(d);
}

static void UnityAxesCalls() {
  // A converted rotation turns a converted vector where the original turns the original.
  var random = new Random(19);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    double x = random.NextDouble() * 2 - 1, y = random.NextDouble() * 2 - 1,
           z = random.NextDouble() * 2 - 1, w = random.NextDouble() * 2 - 1;
    double len = Math.Sqrt(x * x + y * y + z * z + w * w);
    var q = new Quat((float)(x / len), (float)(y / len), (float)(z / len), (float)(w / len));
    var v = new Vec3((float)random.NextDouble(), (float)random.NextDouble() - 0.5f,
                     (float)random.NextDouble() * 2);
    worst = Math.Max(worst, Distance(Rotate(UnityAxes.Rotation(q), UnityAxes.Position(v)),
                                     UnityAxes.Position(Rotate(q, v))));
  }
  Expect(worst < 1e-5, "Rotation(q) turns Position(v) to Position(q v) (" + worst + ")");
  // Unity's yaw: a left turn of 90 degrees faces -X; a plan heading converts to it.
  var left_turn = new Quat(0, (float)Math.Sin(Math.PI / 4), 0, (float)Math.Cos(Math.PI / 4));
  Vec3 faces = Rotate(UnityAxes.Rotation(left_turn), new Vec3(0, 0, 1));
  Expect(Distance(faces, new Vec3(-1, 0, 0)) < 1e-6 &&
             UnityAxes.YawDegrees((float)(Math.PI / 2)) == -90f,
         "a left turn faces Unity's -X (yaw -90)");
  Expect(UnityAxes.GroundPoint(new GroundPose(0.3f, 0.2f, 0)).x == 0.3f &&
             UnityAxes.GroundPoint(new GroundPose(0.3f, 0.2f, 0)).z == 0.2f,
         "a ground point right and ahead is Unity +X, +Z");
  Throws<ArgumentException>(() => UnityAxes.Matrices(new float[15]), "Matrices of 15 floats");

  using (Model model = Model.LoadDefault()) using (Character c = Character.LoadMannequin()) using (
      Plan plan = Plan.Create(model, Request(0.3f, 0.2f, 90))) using (Agent agent =
                                                                          Agent.Create(c, plan)) {
    int n = c.JointCount;
    int[] parents = c.Parents();
    CharacterInfo info = c.Info;
    var locals = new JointTransform[n];
    var models = new float[n * 16];
    // A converted matrix is the product of the converted locals.
    agent.Evaluate(agent.Duration * 0.6f, locals, models);
    UnityAxes.Locals(locals);
    UnityAxes.Matrices(models);
    double fk = ForwardKinematicsError(parents, locals, models);
    Expect(fk < 1e-5, "Matrices(models) = product of Locals(locals) (" + fk + ")");
    // At the end, each foot's reference point (the ground projection of the midpoint of ankle
    // and toe) and heading (ankle -> toe), from the converted pose, are the footprint's
    // GroundPoint and YawDegrees.
    agent.Evaluate(agent.Duration, Span<JointTransform>.Empty, models);
    UnityAxes.Matrices(models);
    AgentState s = agent.State(agent.Duration);
    foreach (Foot f in new[] { Foot.Left, Foot.Right }) {
      LegJoints leg = info.legs[f];
      var ankle = new Vec3(models[leg.ankle * 16 + 12], 0, models[leg.ankle * 16 + 14]);
      var toe = new Vec3(models[leg.toe * 16 + 12], 0, models[leg.toe * 16 + 14]);
      var mid = new Vec3((ankle.x + toe.x) / 2, 0, (ankle.z + toe.z) / 2);
      double d = Distance(mid, UnityAxes.GroundPoint(s.feet[f].pose));
      double yaw = Math.Atan2(toe.x - ankle.x, toe.z - ankle.z) * 180 / Math.PI;
      double dyaw = AngleDifferenceDeg(yaw, UnityAxes.YawDegrees(s.feet[f].pose.heading_rad));
      Expect(d < 1e-3, f + " foot: Unity reference point on GroundPoint of its pose (" + d + " m)");
      Expect(dyaw < 0.5, f + " foot: Unity yaw of ankle->toe is YawDegrees (" + dyaw + " deg off)");
    }
  }
}
}
