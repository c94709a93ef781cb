// CSharp.BindingMatchesTheHeader: the C# binding (plugin/bindings/csharp) against holostep.h and
// the C compiler's view of it.
// - Layouts: every struct's Marshal.SizeOf and every field's Marshal.OffsetOf and size equal what
//   the C compiler gives (layout_dump, a C program printing sizeof / offsetof), field names equal
//   the header's, every struct is blittable (it pins), and every struct of the header is bound.
// - Constants: every enumerator and integer #define of the header has its C# value.
// - Functions: every function the header declares has a DllImport with the same return type and
//   parameters, pointer for pointer and scalar for scalar (a mismatch is a crash, not an error).
//
//   mono HeaderMatchTest.exe LAYOUT_DUMP HOLOSTEP.H
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.RegularExpressions;
using HoloStep;

static class HeaderMatchTest {
  static int failures = 0, checks = 0;

  static void Expect(bool ok, string what) {
    ++checks;
    if (!ok) {
      ++failures;
      Console.Error.WriteLine("FAILED: " + what);
    }
  }

  // The binding's struct for each C struct.
  static readonly Dictionary<string, Type> Structs = new Dictionary<string, Type> {
    { "holostep_ground_pose", typeof(GroundPose) },
    { "holostep_rest_pose", typeof(RestPose) },
    { "holostep_plan_request", typeof(PlanRequest) },
    { "holostep_plan_info", typeof(PlanInfo) },
    { "holostep_footprint", typeof(Footprint) },
    { "holostep_plan_override", typeof(PlanOverride) },
    { "holostep_joint_transform", typeof(JointTransform) },
    { "holostep_character_options", typeof(CharacterOptions) },
    { "holostep_character_info", typeof(CharacterInfo) },
    { "holostep_motion_settings", typeof(MotionSettings) },
    { "holostep_foot_state", typeof(FootState) },
    { "holostep_agent_state", typeof(AgentState) },
    { "holostep_obstacle", typeof(Obstacle) },
  };
  // Structs standing for a fixed C array inside one of the above (their size is the field's).
  static readonly Type[] ArrayStructs = { typeof(Vec3),
                                          typeof(Quat),
                                          typeof(StepCountProbabilities),
                                          typeof(StrategyProbabilities),
                                          typeof(LegJoints),
                                          typeof(LegJointsPair),
                                          typeof(FootStatePair),
                                          typeof(PolygonVertices),
                                          typeof(PolygonVertex) };
  static readonly string[] Handles = { "holostep_model", "holostep_character", "holostep_plan",
                                       "holostep_agent" };

  static int Main(string[] args) {
    if (args.Length != 2) {
      Console.Error.WriteLine("usage: HeaderMatchTest.exe LAYOUT_DUMP HOLOSTEP.H");
      return 2;
    }
    string header = StripComments(File.ReadAllText(args[1]));
    Layouts(RunLayoutDump(args[0]), header);
    Constants(header);
    Functions(header);
    Console.WriteLine(checks + " checks, " + failures + " failed");
    return failures == 0 ? 0 : 1;
  }

  static string StripComments(string text) {
    return Regex.Replace(text, @"/\*.*?\*/", " ", RegexOptions.Singleline);
  }

  static List<string> RunLayoutDump(string path) {
    var start =
        new ProcessStartInfo(path) { RedirectStandardOutput = true, UseShellExecute = false };
    using (Process p = Process.Start(start)) {
      string output = p.StandardOutput.ReadToEnd();
      p.WaitForExit();
      if (p.ExitCode != 0) throw new Exception(path + " exited " + p.ExitCode);
      return output.Split(new[] { '\n' }, StringSplitOptions.RemoveEmptyEntries).ToList();
    }
  }

  static int SizeOf(Type t) {
    if (t.IsEnum) t = Enum.GetUnderlyingType(t);
    return Marshal.SizeOf(t);
  }

  static void Layouts(List<string> dump, string header) {
    var c_sizes = new Dictionary<string, int>();
    var c_fields = new Dictionary<string, List<string[]>>();  // struct -> [field, offset, size]
    foreach (string line in dump) {
      string[] w = line.Split(' ');
      if (w[0] == "struct") {
        c_sizes[w[1]] = int.Parse(w[2]);
        c_fields[w[1]] = new List<string[]>();
      } else {
        string[] name = w[1].Split('.');
        c_fields[name[0]].Add(new[] { name[1], w[2], w[3] });
      }
    }
    // Every struct of the header is in the dump and bound.
    foreach (Match m in Regex.Matches(header, @"typedef\s+struct\s+(holostep_\w+)\s*\{")) {
      string name = m.Groups[1].Value;
      Expect(c_sizes.ContainsKey(name), name + " is in layout_dump.c");
      Expect(Structs.ContainsKey(name), name + " has a C# struct");
    }
    foreach (KeyValuePair<string, Type> s in Structs) {
      Type t = s.Value;
      if (!c_sizes.ContainsKey(s.Key)) {
        Expect(false, s.Key + " printed by layout_dump");
        continue;
      }
      Expect(t.IsLayoutSequential, t.Name + " is LayoutKind.Sequential");
      Expect(Marshal.SizeOf(t) == c_sizes[s.Key], "Marshal.SizeOf(" + t.Name +
                                                      ") = " + Marshal.SizeOf(t) + ", sizeof(" +
                                                      s.Key + ") = " + c_sizes[s.Key]);
      FieldInfo[] fields =
          t.GetFields(BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance);
      string cs_names = string.Join(" ", fields.Select(f => f.Name));
      string c_names = string.Join(" ", c_fields[s.Key].Select(f => f[0]));
      Expect(cs_names == c_names,
             t.Name + " fields [" + cs_names + "] are " + s.Key + "'s [" + c_names + "] in order");
      foreach (string[] cf in c_fields[s.Key]) {
        FieldInfo f = fields.FirstOrDefault(x => x.Name == cf[0]);
        if (f == null) continue;
        int offset = (int)Marshal.OffsetOf(t, f.Name);
        Expect(offset == int.Parse(cf[1]),
               t.Name + "." + f.Name + " at " + offset + ", C at " + cf[1]);
        Expect(SizeOf(f.FieldType) == int.Parse(cf[2]),
               t.Name + "." + f.Name + " is " + SizeOf(f.FieldType) + " bytes, C " + cf[2]);
      }
      Blittable(t);
    }
    foreach (Type t in ArrayStructs) Blittable(t);
    // Nothing else in the binding claims to be a C layout.
    foreach (Type t in typeof(Library).Assembly.GetTypes()) {
      if (t.Namespace != "HoloStep" || !t.IsValueType || t.IsEnum) continue;
      Expect(Structs.ContainsValue(t) || ArrayStructs.Contains(t) || t == typeof(LibraryVersion),
             t.Name + " is a header struct or part of one");
    }
  }

  // A struct with a non-blittable field (bool, string, array) cannot be pinned.
  static void Blittable(Type t) {
    bool ok;
    try {
      GCHandle.Alloc(Activator.CreateInstance(t), GCHandleType.Pinned).Free();
      ok = true;
    } catch (ArgumentException) {
      ok = false;
    }
    Expect(ok, t.Name + " is blittable");
  }

  // "NullPointer" -> "NULL_POINTER", "IO" -> "IO".
  static string Snake(string pascal) {
    var b = new StringBuilder();
    for (int i = 0; i < pascal.Length; ++i) {
      if (i > 0 && char.IsUpper(pascal[i]) && !char.IsUpper(pascal[i - 1])) b.Append('_');
      b.Append(char.ToUpperInvariant(pascal[i]));
    }
    return b.ToString();
  }

  static void Constants(string header) {
    var c = new Dictionary<string, long>();
    foreach (Match m in Regex.Matches(header, @"\b(HOLOSTEP_[A-Z0-9_]+)\s*=\s*(-?\d+)")) {
      c[m.Groups[1].Value] = long.Parse(m.Groups[2].Value);
    }
    foreach (Match m in Regex.Matches(header, @"#define\s+(HOLOSTEP_[A-Z0-9_]+)\s+\(?(-?\d+)\)?")) {
      c[m.Groups[1].Value] = long.Parse(m.Groups[2].Value);
    }
    var cs = new Dictionary<string, long>();
    var prefixes = new Dictionary<Type, string> {
      { typeof(Foot), "HOLOSTEP_FOOT_" },
      { typeof(Strategy), "HOLOSTEP_STRATEGY_" },
      { typeof(StepKind), "HOLOSTEP_STEP_" },
      { typeof(Pivot), "HOLOSTEP_PIVOT_" },
      { typeof(Placement), "HOLOSTEP_PLACEMENT_" },
      { typeof(OverrideKind), "HOLOSTEP_OVERRIDE_" },
      { typeof(FootOption), "HOLOSTEP_FOOT_OPTION_" },
      { typeof(StrategyOption), "HOLOSTEP_STRATEGY_OPTION_" },
      { typeof(PlacementOption), "HOLOSTEP_PLACEMENT_OPTION_" },
      { typeof(GoalFrame), "HOLOSTEP_GOAL_" },
      { typeof(ObstacleShape), "HOLOSTEP_OBSTACLE_" },
    };
    foreach (KeyValuePair<Type, string> p in prefixes) {
      foreach (object v in Enum.GetValues(p.Key)) {
        cs[p.Value + Snake(v.ToString())] = Convert.ToInt64(v);
      }
    }
    foreach (object v in Enum.GetValues(typeof(Status))) {
      string name = v.ToString();
      string prefix = name == "Ok" || name.StartsWith("Plan") ? "HOLOSTEP_" : "HOLOSTEP_ERROR_";
      cs[prefix + Snake(name)] = Convert.ToInt64(v);
    }
    foreach (FieldInfo f in typeof(Limits).GetFields()) {
      cs["HOLOSTEP_" + Snake(f.Name)] = Convert.ToInt64(f.GetValue(null));
    }
    cs["HOLOSTEP_ABI_VERSION"] = Library.BindingAbiVersion;
    c["HOLOSTEP_ABI_VERSION"] = Library.Version.abi;  // generated header: the library's
    foreach (KeyValuePair<string, long> k in c) {
      Expect(cs.ContainsKey(k.Key) && cs[k.Key] == k.Value,
             k.Key + " = " + k.Value + " in C#" +
                 (cs.ContainsKey(k.Key) ? " (is " + cs[k.Key] + ")" : " (missing)"));
    }
    foreach (KeyValuePair<string, long> k in cs) {
      Expect(c.ContainsKey(k.Key), "C# constant " + k.Key + " is in the header");
    }
    Console.WriteLine(c.Count + " constants of the header compared");
  }

  // A C type without const and spaces: "const holostep_agent* const*" -> "holostep_agent**".
  static string CType(string declaration, bool named) {
    string d = declaration.Trim();
    if (named) d = Regex.Replace(d, @"\b\w+$", "");  // the parameter's name
    d = Regex.Replace(d, @"\bconst\b", "").Replace(" ", "");
    return d == "int" ? "int32_t" : d;
  }

  static string CsType(Type t) {
    if (t.IsByRef || t.IsArray) return CsType(t.GetElementType()) + "*";
    if (t == typeof(int)) return "int32_t";
    if (t == typeof(uint)) return "uint32_t";
    if (t == typeof(float)) return "float";
    if (t == typeof(UIntPtr)) return "size_t";
    if (t == typeof(byte)) return "char";
    if (t == typeof(IntPtr)) return "pointer";
    foreach (KeyValuePair<string, Type> s in Structs) {
      if (s.Value == t) return s.Key;
    }
    return "?" + t.Name;
  }

  static bool Same(string c, string cs) {
    if (c == cs) return true;
    if (cs == "char*" && c == "void*") return true;  // bytes in
    if (cs == "pointer") return c.EndsWith("*");     // a handle, or a struct pointer passed NULL
    if (cs == "pointer*") return Handles.Any(h => c == h + "**");  // out handle, handle array
    return false;
  }

  static void Functions(string header) {
    var declared = new SortedSet<string>();
    var natives = typeof(NativeMethods)
                      .GetMethods(BindingFlags.Public | BindingFlags.Static)
                      .Where(m => m.GetCustomAttributes(typeof(DllImportAttribute), false).Any())
                      .ToList();
    var rx = new Regex(
        @"HOLOSTEP_API\s+([^;()]*?)\b(holostep_\w+)\s*\(([^)]*)\)\s*HOLOSTEP_NOEXCEPT\s*;");
    foreach (Match m in rx.Matches(header)) {
      string name = m.Groups[2].Value;
      declared.Add(name);
      string ret = CType(m.Groups[1].Value, false);
      string[] ps = m.Groups[3].Value.Trim() == "void"
                        ? new string[0]
                        : m.Groups[3].Value.Split(',').Select(p => CType(p, true)).ToArray();
      var bound = natives.Where(n => Entry(n) == name).ToList();
      Expect(bound.Count > 0, name + " has a DllImport");
      foreach (MethodInfo n in bound) {
        ParameterInfo[] np = n.GetParameters();
        string sig = name + "(" + string.Join(", ", ps) + ") -> " + ret + " vs C# (" +
                     string.Join(", ", np.Select(p => CsType(p.ParameterType))) + ") -> " +
                     CsType(n.ReturnType);
        bool ok = np.Length == ps.Length && Same(ret, CsType(n.ReturnType));
        for (int i = 0; ok && i < ps.Length; ++i) ok = Same(ps[i], CsType(np[i].ParameterType));
        Expect(ok, "signature " + sig);
      }
    }
    foreach (MethodInfo n in natives) {
      Expect(declared.Contains(Entry(n)), "DllImport " + Entry(n) + " is declared by the header");
    }
    Expect(declared.Count >= 41, declared.Count + " functions found in the header");
    Console.WriteLine(declared.Count + " functions of the header, " + natives.Count +
                      " DllImports compared");
  }

  static string Entry(MethodInfo m) {
    var a = (DllImportAttribute)m.GetCustomAttributes(typeof(DllImportAttribute), false)[0];
    return a.EntryPoint ?? m.Name;
  }
}
