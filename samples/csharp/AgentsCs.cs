// holostep-agents-cs: a batch of agents driven through their plans with the C# binding
// (plugin/bindings/csharp), printing both ankles' model-space positions at eleven times of each
// plan in the lines the C sample prints (samples/c_api), so that the two can be compared:
//
//   agent I DX_M DY_M GAMMA_DEG FOOT
//   pose T LX LY LZ RX RY RZ            (eleven of them, T = duration * k / 10)
//   end I unity left X Y Z YAW right X Y Z YAW
//
// The "end" line is where each foot stands at the end of the plan in Unity's axes (UnityAxes):
// its ground point and its yaw in degrees.
//
//   mono build/bin/holostep-agents-cs.exe [DX_M DY_M GAMMA_DEG auto|left|right]...
//                                         (default: one agent, 0.3 0.2 90 auto)
//
// Every agent is one character (the built-in mannequin) following its own plan; all of them are
// posed at once per time by Agent.EvaluateBatch on two threads, into one caller-owned array.
using System;
using System.Collections.Generic;
using System.Globalization;
using HoloStep;

static class AgentsCs {
  static readonly CultureInfo C = CultureInfo.InvariantCulture;

  static string G9(float v) { return ((double)v).ToString("G9", C); }

  static int Main(string[] args) {
    if (args.Length % 4 != 0) {
      Console.Error.WriteLine("usage: holostep-agents-cs [DX_M DY_M GAMMA_DEG auto|left|right]...");
      return 2;
    }
    if (args.Length == 0) args = new[] { "0.3", "0.2", "90", "auto" };
    LibraryVersion version = Library.Version;
    if (version.abi != Library.BindingAbiVersion) {
      Console.Error.WriteLine("holostep-agents-cs: the library speaks ABI " + version.abi +
                              ", this binding " + Library.BindingAbiVersion);
      return 1;
    }
    Console.WriteLine("holostep " + version);
    int n = args.Length / 4;
    var goals = new GroundPose[n];
    var feet = new FootOption[n];
    try {
      for (int i = 0; i < n; ++i) {
        goals[i] = new GroundPose((float)double.Parse(args[4 * i], C),
                                  (float)double.Parse(args[4 * i + 1], C),
                                  (float)(double.Parse(args[4 * i + 2], C) * (Math.PI / 180.0)));
        feet[i] = ParseFoot(args[4 * i + 3]);
      }
    } catch (FormatException e) {
      Console.Error.WriteLine("holostep-agents-cs: " + e.Message);
      return 2;
    }
    try {
      Run(goals, feet, args);
    } catch (HoloStepException e) {  // a refused request: the library's status and message
      Console.Error.WriteLine("holostep-agents-cs: " + e.StatusName + ": " + e.Message);
      return 1;
    }
    return 0;
  }

  // [docs:begin] the C# binding in use (docs/c-api.md quotes this block)
  // One agent of the mannequin per goal (x right, y ahead, heading counter-clockwise), all posed
  // at once by one batch call per time into one caller-owned array.
  static void Run(GroundPose[] goals, FootOption[] feet, string[] args) {
    int n = goals.Length;
    var agents = new Agent[n];
    using (Model model = Model.LoadDefault()) using (Character character =
                                                         Character.LoadMannequin()) {
      try {
        for (int i = 0; i < n; ++i) {
          PlanRequest request = PlanRequest.Defaults();  // the defaults and the struct's size
          request.goal = goals[i];
          request.starting_foot = feet[i];
          using (Plan plan = Plan.Create(model, request)) {  // HoloStepException if refused
            agents[i] = Agent.Create(character, plan);       // the agent keeps its own copy
          }
        }
        // Agent i's joints at [i * joints, (i + 1) * joints), 16 floats (a 4x4 matrix) each.
        CharacterInfo info = character.Info;
        int joints = info.joint_count;
        var models = new float[n * joints * Limits.MatrixFloats];
        var times = new float[n];
        var rows = new List<string>[n];
        for (int i = 0; i < n; ++i) rows[i] = new List<string>();
        for (int k = 0; k <= 10; ++k) {
          // The C sample's times, rounded to float at each step as C does: duration * k / 10.
          for (int i = 0; i < n; ++i) times[i] = (float)((float)(agents[i].Duration * k) / 10.0f);
          Agent.EvaluateBatch(agents, times, Span<JointTransform>.Empty, models, threadCount: 2);
          for (int i = 0; i < n; ++i) {
            int l = (i * joints + info.legs.left.ankle) * Limits.MatrixFloats;
            int r = (i * joints + info.legs.right.ankle) * Limits.MatrixFloats;
            rows[i].Add("pose " + G9(times[i]) + " " + G9(models[l + 12]) + " " +
                        G9(models[l + 13]) + " " + G9(models[l + 14]) + " " + G9(models[r + 12]) +
                        " " + G9(models[r + 13]) + " " + G9(models[r + 14]));
          }
        }
        for (int i = 0; i < n; ++i) {
          Console.WriteLine("agent " + i + " " + string.Join(" ", args, 4 * i, 4));
          foreach (string row in rows[i]) Console.WriteLine(row);
          // Where each foot stands at the end, in Unity's axes.
          AgentState end = agents[i].State(agents[i].Duration);
          Console.WriteLine("end " + i + " unity left " + Unity(end.feet.left.pose) + " right " +
                            Unity(end.feet.right.pose));
        }
      } finally {
        foreach (Agent a in agents) {
          if (a != null) a.Dispose();
        }
      }
    }
  }

  // A foot's ground pose in Unity's axes: its position on the ground and its yaw in degrees.
  static string Unity(GroundPose p) {
    Vec3 at = UnityAxes.GroundPoint(p);
    return G9(at.x) + " " + G9(at.y) + " " + G9(at.z) + " " +
           G9(UnityAxes.YawDegrees(p.heading_rad));
  }
  // [docs:end]

  static FootOption ParseFoot(string s) {
    switch (s) {
      case "auto": return FootOption.Auto;
      case "left": return FootOption.Left;
      case "right": return FootOption.Right;
      default: throw new FormatException("foot: '" + s + "' is not auto, left or right");
    }
  }
}
