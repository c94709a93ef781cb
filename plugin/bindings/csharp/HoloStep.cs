// HoloStep for C# (Unity, Mono, .NET): the C ABI of libholostep (docs/c-api.md, "C#") behind
// SafeHandle objects and exceptions. No Unity dependency: a Unity project copies the four files of
// plugin/bindings/csharp into Assets/Plugins/HoloStep/ beside libholostep.so (Unity 2021.2 or
// later, for Span<T>); Mono compiles them with `mcs -langversion:7.2`.
//
// Ownership. Model, Character, Plan and Agent each own one library handle and are SafeHandles:
// Dispose() (or `using`) frees it at once; an object a caller forgets is freed by its finalizer, so
// nothing leaks (Library.LiveHandleCount returns to where it was). A call holds a reference on
// every object it passes (SafeHandle.DangerousAddRef), so disposing one on another thread waits for
// the call to finish. An Agent copies its plan and keeps its character alive inside the library:
// both may be disposed before it.
//
// Errors. A status other than Ok becomes a HoloStepException carrying the status and
// holostep_last_error() (the function, the argument and the reason). A null argument goes to the
// library as NULL and comes back as such an exception (Status.NullPointer, naming the argument),
// a NaN or infinite number as Status.NonFinite, a struct with a wrong `size` as Status.BadSize:
// the library checks, the binding does not re-implement its checks. A disposed object throws
// ObjectDisposedException before any call is made. The few checks the binding adds are the ones the
// C side cannot make: an array shorter than a count the C function trusts, a string with a NUL.
//
// Outputs. Pose, footprint and parent outputs go into caller-owned spans (an array converts to a
// Span<T> implicitly): nothing is allocated per frame. An empty span passes NULL.
//
// Axes. Every number is in the C ABI's frames (model space = the glTF scene: right-handed, +Y up,
// +Z the character's facing; plan ground frame: x right, y forward). UnityAxes.cs converts to
// Unity's left-handed frame and says where and why.
using System;
using System.Runtime.InteropServices;
using System.Text;

namespace HoloStep {

// A call the library refused: the status and the library's message.
public sealed class HoloStepException : Exception {
  public Status Status { get; private set; }
  // The library's stable identifier of the status ("null_pointer", "goal_too_far", ...).
  public string StatusName { get; private set; }

  public HoloStepException(Status status, string message)
      : base(string.IsNullOrEmpty(message) ? Library.StatusName(status) : message) {
    Status = status;
    StatusName = Library.StatusName(status);
  }
}

// What concerns no object: versions, live handles, status names, the JSON planning entry points.
public static class Library {
  // The ABI this binding was written for (HOLOSTEP_ABI_VERSION of its header).
  public const uint BindingAbiVersion = 1;

  // This thread's message of its last call into the library ("" after a success).
  public static string LastError() { return Utf8String(NativeMethods.holostep_last_error()); }

  public static string StatusName(Status status) {
    return Utf8String(NativeMethods.holostep_status_name((int)status));
  }

  public static LibraryVersion Version {
    get {
      LibraryVersion v;
      Check(NativeMethods.holostep_version(out v.abi, out v.major, out v.minor, out v.patch));
      return v;
    }
  }

  // Handles alive in the library, of every kind (leak checks).
  public static long LiveHandleCount {
    get {
      UIntPtr n;
      Check(NativeMethods.holostep_live_handle_count(out n));
      return (long)n.ToUInt64();
    }
  }

  // holostep_plan_json: the holostep.plan/1 JSON `holostep plan --request` prints for a request
  // (docs/c-api.md lists the keys), planned with the built-in model.
  public static string PlanJson(string requestJson) {
    return Encoding.UTF8.GetString(PlanJsonUtf8(Z(requestJson, "requestJson")));
  }

  // The same on bytes, both ways: the request as UTF-8 (with or without a final NUL), the answer
  // as the library wrote it (its bytes are `holostep plan`'s).
  public static byte[] PlanJsonUtf8(byte[] requestUtf8) {
    byte[] request = Terminated(requestUtf8, "requestUtf8");
    return Text((ref byte o, UIntPtr n, out UIntPtr w) =>
                    NativeMethods.holostep_plan_json(request, ref o, n, out w));
  }

  // holostep_model_plan_json(NULL, ...): the rules alone (`holostep plan --no-model`).
  public static string PlanJsonWithRulesOnly(string requestJson) {
    byte[] request = Z(requestJson, "requestJson");
    return Encoding.UTF8.GetString(
        Text((ref byte o, UIntPtr n, out UIntPtr w) =>
                 NativeMethods.holostep_model_plan_json(IntPtr.Zero, request, ref o, n, out w)));
  }

  // Throws the library's status and message unless `status` is Ok. Call it right after the call,
  // on the same thread (the message is per thread, replaced by the next call).
  public static void Check(int status) {
    if (status != (int)Status.Ok) throw new HoloStepException((Status)status, LastError());
  }

  // ---- helpers of the binding ----

  // A NUL-terminated UTF-8 copy of `s` (null stays null: the library's NULL).
  internal static byte[] Z(string s, string what) {
    if (s == null) return null;
    if (s.IndexOf('\0') >= 0) {
      throw new ArgumentException(what + ": contains a NUL character (C strings end at one)", what);
    }
    byte[] b = new byte[Encoding.UTF8.GetByteCount(s) + 1];
    Encoding.UTF8.GetBytes(s, 0, s.Length, b, 0);
    return b;
  }

  // `bytes` NUL-terminated: as they are when they end with their only NUL, else copied with one.
  internal static byte[] Terminated(byte[] bytes, string what) {
    if (bytes == null) return null;
    int nul = Array.IndexOf(bytes, (byte)0);
    if (nul == bytes.Length - 1) return bytes;
    if (nul >= 0) {
      throw new ArgumentException(
          what + ": a NUL byte at offset " + nul + " (C strings end at one)", what);
    }
    byte[] z = new byte[bytes.Length + 1];
    Buffer.BlockCopy(bytes, 0, z, 0, bytes.Length);
    return z;
  }

  internal static string Utf8String(IntPtr p) {
    if (p == IntPtr.Zero) return null;
    int n = 0;
    while (Marshal.ReadByte(p, n) != 0) ++n;
    byte[] b = new byte[n];
    Marshal.Copy(p, b, 0, n);
    return Encoding.UTF8.GetString(b);
  }

  internal delegate int TextCall(ref byte output, UIntPtr size, out UIntPtr written);

  [ThreadStatic]
  static byte[] text_scratch;

  // The strings contract (docs/c-api.md): a first call into this thread's scratch buffer; when it
  // is too small, one more with the length the library asked for. The text without its NUL.
  internal static byte[] Text(TextCall call) {
    byte[] buf = text_scratch ?? (text_scratch = new byte[16384]);
    UIntPtr written;
    int status = call(ref buf[0], (UIntPtr)buf.Length, out written);
    if (status == (int)Status.BufferTooSmall) {
      ulong needed = written.ToUInt64() + 1;
      if (needed > int.MaxValue) throw new OutOfMemoryException("a text of " + needed + " bytes");
      buf = text_scratch = new byte[(int)needed];
      status = call(ref buf[0], (UIntPtr)buf.Length, out written);
    }
    Check(status);
    byte[] text = new byte[(int)written.ToUInt64()];
    Buffer.BlockCopy(buf, 0, text, 0, text.Length);
    return text;
  }

  // The first element of a span as a `ref` argument; NULL for an empty span.
  internal static ref T First<T>(Span<T> s) {
    if (s.IsEmpty) s = default(Span<T>);
    return ref MemoryMarshal.GetReference(s);
  }

  internal static ref T First<T>(ReadOnlySpan<T> s) {
    if (s.IsEmpty) s = default(ReadOnlySpan<T>);
    return ref MemoryMarshal.GetReference(s);
  }

  // How many joints a pose call may write: what each non-empty array holds.
  internal static UIntPtr JointCapacity(Span<JointTransform> locals, Span<float> models) {
    int matrices = models.Length / Limits.MatrixFloats;
    if (locals.IsEmpty) return (UIntPtr)matrices;
    if (models.IsEmpty) return (UIntPtr)locals.Length;
    return (UIntPtr)Math.Min(locals.Length, matrices);
  }
}

// The loading options of a glTF character (holostep_character_options), as managed values.
public sealed class CharacterLoadOptions {
  public float MetresPerUnit;  // 0: guessed from the rest height (m, cm or mm)
  public string Skin;          // null: the skin with legs; else a skin index or name
  public string RigMapJson;    // null: legs by joint names; else holostep.rig-map/1 JSON
  public string LayerClip;     // null: none; else the file's animation on the upper body
  public string BaseDir;       // memory loads: where a .gltf's external files are

  // The C struct with the strings in unmanaged memory, freed by Dispose.
  internal sealed class Native : IDisposable {
    public CharacterOptions options = CharacterOptions.Defaults();
    public Native(CharacterLoadOptions o) {
      try {
        options.metres_per_unit = o.MetresPerUnit;
        options.skin = Alloc(o.Skin, "Skin");
        options.rig_map_json = Alloc(o.RigMapJson, "RigMapJson");
        options.layer_clip = Alloc(o.LayerClip, "LayerClip");
        options.base_dir = Alloc(o.BaseDir, "BaseDir");
      } catch {
        Dispose();
        throw;
      }
    }
    static IntPtr Alloc(string s, string what) {
      byte[] z = Library.Z(s, what);
      if (z == null) return IntPtr.Zero;
      IntPtr p = Marshal.AllocHGlobal(z.Length);
      Marshal.Copy(z, 0, p, z.Length);
      return p;
    }
    public void Dispose() {
      foreach (IntPtr p in new[] { options.skin, options.rig_map_json, options.layer_clip,
                                   options.base_dir }) {
        if (p != IntPtr.Zero) Marshal.FreeHGlobal(p);
      }
      options.skin = options.rig_map_json = options.layer_clip = options.base_dir = IntPtr.Zero;
    }
  }
}

// A library handle: the base of Model, Character, Plan and Agent.
public abstract class HoloStepHandle : SafeHandle {
  protected HoloStepHandle() : base(IntPtr.Zero, true) {}

  public override bool IsInvalid {
    get { return handle == IntPtr.Zero; }
  }

  // holostep_*_destroy of this kind.
  protected abstract int Destroy(IntPtr raw);

  // False when the library refused (a handle destroyed behind the binding's back): nothing leaks
  // either way.
  protected override bool ReleaseHandle() { return Destroy(handle) == (int)Status.Ok; }

  internal void Adopt(IntPtr raw) { SetHandle(raw); }

  // The raw handle for one call, referenced until Leave: Dispose() meanwhile waits for it.
  internal IntPtr Enter(ref bool entered) {
    if (IsClosed) {
      throw new ObjectDisposedException(GetType().Name,
                                        "this HoloStep " + GetType().Name + " was disposed");
    }
    DangerousAddRef(ref entered);
    return handle;
  }

  internal void Leave(bool entered) {
    if (entered) DangerousRelease();
  }

  // A possibly-null argument: null passes NULL (the library names the argument).
  internal static IntPtr Enter(HoloStepHandle h, ref bool entered) {
    return h == null ? IntPtr.Zero : h.Enter(ref entered);
  }

  internal static void Leave(HoloStepHandle h, bool entered) {
    if (h != null) h.Leave(entered);
  }
}

// A stepping model (holostep.model/1).
public sealed class Model : HoloStepHandle {
  Model() {}
  protected override int Destroy(IntPtr raw) { return NativeMethods.holostep_model_destroy(raw); }

  public static Model LoadFile(string path) {
    var m = new Model();
    IntPtr raw;
    Library.Check(NativeMethods.holostep_model_load_file(Library.Z(path, "path"), out raw));
    m.Adopt(raw);
    return m;
  }

  // The bytes of a holostep.model/1 file (copied); `name` stands for them in messages.
  public static Model LoadMemory(ReadOnlySpan<byte> data, string name = null) {
    var m = new Model();
    IntPtr raw;
    Library.Check(NativeMethods.holostep_model_load_memory(
        ref Library.First(data), (UIntPtr)data.Length, Library.Z(name, "name"), out raw));
    m.Adopt(raw);
    return m;
  }

  // The model built into the library (the one `holostep plan` uses by default).
  public static Model LoadDefault() {
    var m = new Model();
    IntPtr raw;
    Library.Check(NativeMethods.holostep_model_load_default(out raw));
    m.Adopt(raw);
    return m;
  }

  public int SubjectCount {
    get {
      bool entered = false;
      try {
        int n;
        Library.Check(NativeMethods.holostep_model_subject_count(Enter(ref entered), out n));
        return n;
      } finally {
        Leave(entered);
      }
    }
  }

  // The index of subject `id` (for PlanRequest.subject); Status.NotFound when there is none.
  public int FindSubject(string id) {
    bool entered = false;
    try {
      int index;
      Library.Check(NativeMethods.holostep_model_find_subject(Enter(ref entered),
                                                              Library.Z(id, "id"), out index));
      return index;
    } finally {
      Leave(entered);
    }
  }

  // holostep_model_plan_json: Library.PlanJson with this model.
  public string PlanJson(string requestJson) {
    return Encoding.UTF8.GetString(PlanJsonUtf8(Library.Z(requestJson, "requestJson")));
  }

  public byte[] PlanJsonUtf8(byte[] requestUtf8) {
    byte[] request = Library.Terminated(requestUtf8, "requestUtf8");
    bool entered = false;
    try {
      IntPtr self = Enter(ref entered);
      return Library.Text(
          (ref byte o, UIntPtr n, out UIntPtr w) =>
              NativeMethods.holostep_model_plan_json(self, request, ref o, n, out w));
    } finally {
      Leave(entered);
    }
  }
}

// A rigged character (a skinned glTF, or the built-in mannequin).
public sealed class Character : HoloStepHandle {
  Character() {}
  protected override int Destroy(IntPtr raw) {
    return NativeMethods.holostep_character_destroy(raw);
  }

  // A .gltf / .glb file; `options` null: the defaults (legs found by joint names).
  public static Character LoadFile(string path, CharacterLoadOptions options = null) {
    var c = new Character();
    IntPtr raw;
    byte[] p = Library.Z(path, "path");
    if (options == null) {
      Library.Check(NativeMethods.holostep_character_load_file(p, IntPtr.Zero, out raw));
    } else {
      using (var native = new CharacterLoadOptions.Native(options)) {
        Library.Check(NativeMethods.holostep_character_load_file(p, ref native.options, out raw));
      }
    }
    c.Adopt(raw);
    return c;
  }

  // The bytes of a .glb (or a .gltf with options.BaseDir for its external files); `name` stands
  // for them in messages.
  public static Character LoadMemory(ReadOnlySpan<byte> data, string name,
                                     CharacterLoadOptions options = null) {
    var c = new Character();
    IntPtr raw;
    byte[] n = Library.Z(name, "name");
    if (options == null) {
      Library.Check(NativeMethods.holostep_character_load_memory(
          ref Library.First(data), (UIntPtr)data.Length, n, IntPtr.Zero, out raw));
    } else {
      using (var native = new CharacterLoadOptions.Native(options)) {
        Library.Check(NativeMethods.holostep_character_load_memory(
            ref Library.First(data), (UIntPtr)data.Length, n, ref native.options, out raw));
      }
    }
    c.Adopt(raw);
    return c;
  }

  // HoloStep's 23-joint, 1.75 m mannequin (joint names after Unreal's: pelvis, thigh_l, ...).
  public static Character LoadMannequin() {
    var c = new Character();
    IntPtr raw;
    Library.Check(NativeMethods.holostep_character_load_mannequin(out raw));
    c.Adopt(raw);
    return c;
  }

  public CharacterInfo Info {
    get {
      bool entered = false;
      try {
        var info = new CharacterInfo { size = (uint)Marshal.SizeOf(typeof(CharacterInfo)) };
        Library.Check(NativeMethods.holostep_character_info_get(Enter(ref entered), ref info));
        return info;
      } finally {
        Leave(entered);
      }
    }
  }

  public int JointCount {
    get {
      bool entered = false;
      try {
        int n;
        Library.Check(NativeMethods.holostep_character_joint_count(Enter(ref entered), out n));
        return n;
      } finally {
        Leave(entered);
      }
    }
  }

  // Joint `index`'s name (file order, skin.joints).
  public string JointName(int index) {
    bool entered = false;
    try {
      IntPtr self = Enter(ref entered);
      return Encoding.UTF8.GetString(Library.Text(
          (ref byte o, UIntPtr n, out UIntPtr w) =>
              NativeMethods.holostep_character_joint_name(self, index, ref o, n, out w)));
    } finally {
      Leave(entered);
    }
  }

  // The index of the joint named exactly `name`; Status.NotFound when there is none.
  public int FindJoint(string name) {
    bool entered = false;
    try {
      int index;
      Library.Check(NativeMethods.holostep_character_find_joint(
          Enter(ref entered), Library.Z(name, "name"), out index));
      return index;
    } finally {
      Leave(entered);
    }
  }

  // Each joint's parent (-1 for a root) into output[0 .. JointCount); returns JointCount.
  public int Parents(Span<int> output) {
    bool entered = false;
    try {
      UIntPtr written;
      Library.Check(NativeMethods.holostep_character_parents(
          Enter(ref entered), ref Library.First(output), (UIntPtr)output.Length, out written));
      return (int)written.ToUInt64();
    } finally {
      Leave(entered);
    }
  }

  public int[] Parents() {
    int[] parents = new int[JointCount];
    Parents(parents);
    return parents;
  }

  // The rest pose, as Agent.Evaluate writes a pose (either span may be empty, not both).
  public void RestPose(Span<JointTransform> locals, Span<float> models) {
    bool entered = false;
    try {
      Library.Check(NativeMethods.holostep_character_rest_pose(
          Enter(ref entered), ref Library.First(locals), ref Library.First(models),
          Library.JointCapacity(locals, models)));
    } finally {
      Leave(entered);
    }
  }
}

// A footprint plan (holostep.plan/1).
public sealed class Plan : HoloStepHandle {
  Plan() {}
  protected override int Destroy(IntPtr raw) { return NativeMethods.holostep_plan_destroy(raw); }

  // Plans `request` with `model`; a null model plans with the rules alone (`--no-model`). A
  // refusal is a HoloStepException with a Plan* status naming the request field.
  public static Plan Create(Model model, PlanRequest request) {
    var p = new Plan();
    bool entered = false;
    try {
      IntPtr raw;
      Library.Check(NativeMethods.holostep_plan_create(HoloStepHandle.Enter(model, ref entered),
                                                       ref request, out raw));
      p.Adopt(raw);
      return p;
    } finally {
      HoloStepHandle.Leave(model, entered);
    }
  }

  // The same among obstacles (docs/c-api.md, "Obstacles"): the plan keeps clear of each, or the
  // refusal is a HoloStepException with Status.PlanNoClearPlan naming the obstacle.
  public static Plan CreateAmongObstacles(Model model, PlanRequest request,
                                          ReadOnlySpan<Obstacle> obstacles) {
    var p = new Plan();
    bool entered = false;
    try {
      IntPtr raw;
      Library.Check(NativeMethods.holostep_plan_create_among_obstacles(
          HoloStepHandle.Enter(model, ref entered), ref request, ref Library.First(obstacles),
          (UIntPtr)obstacles.Length, out raw));
      p.Adopt(raw);
      return p;
    } finally {
      HoloStepHandle.Leave(model, entered);
    }
  }

  // A holostep.plan/1 document (what `holostep plan` writes) as a plan.
  public static Plan FromJson(string planJson) {
    var p = new Plan();
    IntPtr raw;
    Library.Check(NativeMethods.holostep_plan_from_json(Library.Z(planJson, "planJson"), out raw));
    p.Adopt(raw);
    return p;
  }

  public PlanInfo Info {
    get {
      bool entered = false;
      try {
        var info = new PlanInfo { size = (uint)Marshal.SizeOf(typeof(PlanInfo)) };
        Library.Check(NativeMethods.holostep_plan_info_get(Enter(ref entered), ref info));
        return info;
      } finally {
        Leave(entered);
      }
    }
  }

  // The footprints in order into output; returns how many (Status.BufferTooSmall, nothing
  // written, when output holds fewer).
  public int Footprints(Span<Footprint> output) {
    bool entered = false;
    try {
      UIntPtr written;
      Library.Check(NativeMethods.holostep_plan_footprints(
          Enter(ref entered), ref Library.First(output), (UIntPtr)output.Length, out written));
      return (int)written.ToUInt64();
    } finally {
      Leave(entered);
    }
  }

  public Footprint[] Footprints() {
    var all = new Footprint[Limits.MaxFootprints];
    int n = Footprints(all);
    Array.Resize(ref all, n);
    return all;
  }

  // The choices the planner changed, as Footprints.
  public int Overrides(Span<PlanOverride> output) {
    bool entered = false;
    try {
      UIntPtr written;
      Library.Check(NativeMethods.holostep_plan_overrides(
          Enter(ref entered), ref Library.First(output), (UIntPtr)output.Length, out written));
      return (int)written.ToUInt64();
    } finally {
      Leave(entered);
    }
  }

  public PlanOverride[] Overrides() {
    var all = new PlanOverride[Limits.MaxOverrides];
    int n = Overrides(all);
    Array.Resize(ref all, n);
    return all;
  }

  // The plan's pelvis ground trajectory at t_s (held before the start and after the end).
  public GroundPose PelvisAt(float t_s) {
    bool entered = false;
    try {
      GroundPose pose;
      Library.Check(NativeMethods.holostep_plan_pelvis_at(Enter(ref entered), t_s, out pose));
      return pose;
    } finally {
      Leave(entered);
    }
  }

  // holostep.plan/1 JSON, one line and its final newline.
  public string ToJson() { return Encoding.UTF8.GetString(ToJsonUtf8()); }

  public byte[] ToJsonUtf8() {
    bool entered = false;
    try {
      IntPtr self = Enter(ref entered);
      return Library.Text((ref byte o, UIntPtr n, out UIntPtr w) =>
                              NativeMethods.holostep_plan_to_json(self, ref o, n, out w));
    } finally {
      Leave(entered);
    }
  }
}

// A character following a plan. Evaluation changes nothing: any number of threads may evaluate one
// agent at once.
public sealed class Agent : HoloStepHandle {
  Agent() {}
  protected override int Destroy(IntPtr raw) { return NativeMethods.holostep_agent_destroy(raw); }

  // `settings` null: the motion's defaults.
  public static Agent Create(Character character, Plan plan, MotionSettings? settings = null) {
    var a = new Agent();
    bool c_entered = false, p_entered = false;
    try {
      IntPtr c = HoloStepHandle.Enter(character, ref c_entered);
      IntPtr p = HoloStepHandle.Enter(plan, ref p_entered);
      IntPtr raw;
      if (settings.HasValue) {
        MotionSettings s = settings.Value;
        Library.Check(NativeMethods.holostep_agent_create(c, p, ref s, out raw));
      } else {
        Library.Check(NativeMethods.holostep_agent_create(c, p, IntPtr.Zero, out raw));
      }
      a.Adopt(raw);
      return a;
    } finally {
      HoloStepHandle.Leave(plan, p_entered);
      HoloStepHandle.Leave(character, c_entered);
    }
  }

  public float Duration {
    get {
      bool entered = false;
      try {
        float d;
        Library.Check(NativeMethods.holostep_agent_duration(Enter(ref entered), out d));
        return d;
      } finally {
        Leave(entered);
      }
    }
  }

  public int JointCount {
    get {
      bool entered = false;
      try {
        int n;
        Library.Check(NativeMethods.holostep_agent_joint_count(Enter(ref entered), out n));
        return n;
      } finally {
        Leave(entered);
      }
    }
  }

  // The pose at plan time t_s (clamped to [0, Duration]) in the character's joint order: local TRS
  // into `locals` and/or column-major model matrices (Limits.MatrixFloats per joint) into
  // `models`; either may be empty, not both. Allocates nothing.
  public void Evaluate(float t_s, Span<JointTransform> locals, Span<float> models) {
    bool entered = false;
    try {
      Library.Check(NativeMethods.holostep_agent_evaluate(
          Enter(ref entered), t_s, ref Library.First(locals), ref Library.First(models),
          Library.JointCapacity(locals, models)));
    } finally {
      Leave(entered);
    }
  }

  public AgentState State(float t_s) {
    bool entered = false;
    try {
      var state = new AgentState { size = (uint)Marshal.SizeOf(typeof(AgentState)) };
      Library.Check(NativeMethods.holostep_agent_state_get(Enter(ref entered), t_s, ref state));
      return state;
    } finally {
      Leave(entered);
    }
  }

  // The agent's plan's footprints, as Plan.Footprints.
  public int Footprints(Span<Footprint> output) {
    bool entered = false;
    try {
      UIntPtr written;
      Library.Check(NativeMethods.holostep_agent_footprints(
          Enter(ref entered), ref Library.First(output), (UIntPtr)output.Length, out written));
      return (int)written.ToUInt64();
    } finally {
      Leave(entered);
    }
  }

  public Footprint[] Footprints() {
    var all = new Footprint[Limits.MaxFootprints];
    int n = Footprints(all);
    Array.Resize(ref all, n);
    return all;
  }

  [ThreadStatic]
  static IntPtr[] batch_scratch;

  // Many agents of one character: agents[i] at times_s[i] into joints
  // [i * joint_count, (i + 1) * joint_count) of `locals` and/or `models`. threadCount: 1 the
  // calling thread, N > 1 threads started for the call, 0 one per hardware thread. Every agent is
  // checked before any pose is written. Allocates nothing after a thread's first call of a size.
  public static void EvaluateBatch(Agent[] agents, ReadOnlySpan<float> times_s,
                                   Span<JointTransform> locals, Span<float> models,
                                   int threadCount = 1) {
    int count = agents == null ? 0 : agents.Length;
    // The C side reads agent_count times: a shorter span would be read past its end.
    if (agents != null && !times_s.IsEmpty && times_s.Length != count) {
      throw new ArgumentException("times_s: " + times_s.Length + " times for " + count + " agents",
                                  "times_s");
    }
    IntPtr[] raw = null;
    int entered = 0;
    try {
      if (agents != null) {
        raw = batch_scratch;
        if (raw == null || raw.Length < Math.Max(count, 1)) {
          raw = batch_scratch = new IntPtr[Math.Max(count, 1)];
        }
        // A disposed agent throws here; those entered before it are left in `finally`.
        for (; entered < count; ++entered) {
          bool ok = false;
          raw[entered] = HoloStepHandle.Enter(agents[entered], ref ok);
        }
      }
      Library.Check(NativeMethods.holostep_agents_evaluate(
          raw, (UIntPtr)count, ref Library.First(times_s), ref Library.First(locals),
          ref Library.First(models), Library.JointCapacity(locals, models), threadCount));
    } finally {
      for (int i = 0; i < entered; ++i) {
        if (agents[i] != null) agents[i].Leave(true);
      }
    }
  }
}

}  // namespace HoloStep
