// The plain structs and enums of <holostep/holostep.h>, blittable, in the header's field order with
// the header's field names (so docs/c-api.md's layout table reads for both languages). A fixed C
// array becomes a small struct of named fields with an indexer (StepCountProbabilities,
// LegJointsPair, ...) instead of an `unsafe fixed` buffer, so the binding needs no unsafe code
// (Unity's "Allow unsafe code" stays off). Sizes and every field offset are compared with the C
// compiler's by the test CSharp.LayoutsMatchTheHeader.
using System;
using System.Runtime.InteropServices;

namespace HoloStep {

// ---- statuses ----

// A call's result: 0, a HOLOSTEP_ERROR_* code, or a HOLOSTEP_PLAN_* refusal (100 + the planner's
// status). Library.StatusName gives the library's identifier.
public enum Status {
  Ok = 0,
  NullPointer = 1,
  InvalidHandle = 2,
  BadSize = 3,
  NonFinite = 4,
  InvalidArgument = 5,
  BufferTooSmall = 6,
  IO = 7,
  BadData = 8,
  NotFound = 9,
  CannotAnimate = 10,
  OutOfMemory = 11,
  Internal = 12,
  PlanNonFiniteInput = 102,
  PlanBodyHeightNotPositive = 103,
  PlanBodyHeightImplausible = 104,
  PlanCoordinateOutOfRange = 105,
  PlanFeetCrossed = 106,
  PlanFeetOverlapping = 107,
  PlanStartOutsideLimits = 108,
  PlanGoalTooFar = 109,  // farther than a repositioning: use locomotion
  PlanBadOption = 110,
  PlanBadLimits = 111,
  PlanNoFeasiblePlan = 112,
  PlanNoClearPlan = 113,      // no plan tried keeps clear of the obstacles
  PlanBadObstacle = 114,      // an obstacle that is not valid (the message names it)
  PlanStartInObstacle = 115,  // the start pelvis or a foot stands in an obstacle
  PlanBadRequestJson = 120,
}

// ---- vocabulary ----

public enum Foot { Left = 0, Right = 1 }
public enum Strategy { LineOfSight = 0, ShortestPath = 1, Other = 2 }
public enum StepKind { Forward = 0, Side = 1, Back = 2, Pivot = 3 }
public enum Pivot { None = 0, Heel = 1, Toe = 2 }
public enum Placement { None = 0, Exemplar = 1, Rule = 2, Aggregate = 3 }
// ObstacleDetour: footprints moved to keep clear of an obstacle (`used`: the largest move, mm).
public enum OverrideKind {
  StepCountRaised = 0,
  StartingFootChanged = 1,
  StrategyChanged = 2,
  ObstacleDetour = 3
}
public enum ObstacleShape { Circle = 0, Polygon = 1 }
public enum FootOption { Auto = 0, Left = 1, Right = 2 }
public enum StrategyOption { Auto = 0, LineOfSight = 1, ShortestPath = 2 }
// Auto: the model's captured exemplars where one is near the request, the rules elsewhere.
public enum PlacementOption { Auto = 0, Rule = 1 }
public enum GoalFrame { InStartPelvisFrame = 0, InWorldFrame = 1 }

public static class Limits {
  public const int AutoStepCount = -1;  // HOLOSTEP_AUTO_STEP_COUNT
  public const int Population = -1;     // HOLOSTEP_POPULATION
  public const int MaxFootprints = 16;  // HOLOSTEP_MAX_FOOTPRINTS
  public const int MaxOverrides = 4;    // HOLOSTEP_MAX_OVERRIDES
  public const int StrategyCount = 3;   // HOLOSTEP_STRATEGY_COUNT
  public const int MatrixFloats = 16;   // HOLOSTEP_MATRIX_FLOATS: a column-major 4x4 matrix
  public const int MaxObstacles = 16;   // HOLOSTEP_MAX_OBSTACLES
  public const int MaxPolygonVertices = 8;  // HOLOSTEP_MAX_POLYGON_VERTICES
}

// ---- small vectors (model space: glTF, right-handed; UnityAxes converts) ----

[StructLayout(LayoutKind.Sequential)]
public struct Vec3 {
  public float x, y, z;
  public Vec3(float x, float y, float z) {
    this.x = x;
    this.y = y;
    this.z = z;
  }
  public override string ToString() { return "(" + x + ", " + y + ", " + z + ")"; }
}

// A unit quaternion in glTF order x, y, z, w.
[StructLayout(LayoutKind.Sequential)]
public struct Quat {
  public float x, y, z, w;
  public Quat(float x, float y, float z, float w) {
    this.x = x;
    this.y = y;
    this.z = z;
    this.w = w;
  }
  public override string ToString() { return "(" + x + ", " + y + ", " + z + ", " + w + ")"; }
}

// ---- plans ----

// A pose on the ground plane, plan ground frame: metres, x right, y forward, heading in radians
// counter-clockwise from +y seen from above (UnityAxes.GroundPoint and YawDegrees convert).
[StructLayout(LayoutKind.Sequential)]
public struct GroundPose {
  public float x_m, y_m, heading_rad;
  public GroundPose(float x_m, float y_m, float heading_rad) {
    this.x_m = x_m;
    this.y_m = y_m;
    this.heading_rad = heading_rad;
  }
}

// The pelvis and both feet at rest.
[StructLayout(LayoutKind.Sequential)]
public struct RestPose {
  public GroundPose pelvis, left, right;
}

// What a plan is asked for (the options of `holostep plan`). `size` must be the C struct's: start
// from PlanRequest.Defaults() (a `new PlanRequest()` has size 0, which the library refuses with
// Status.BadSize).
[StructLayout(LayoutKind.Sequential)]
public struct PlanRequest {
  public uint size;
  public FootOption starting_foot;
  public int step_count;  // Limits.AutoStepCount or 0..Limits.MaxFootprints
  public StrategyOption strategy;
  public PlacementOption placement;
  public int subject;  // Limits.Population or a subject index of the model
  public GoalFrame goal_frame;
  public int has_start;  // 0: the default start (docs/c-api.md); 1: `start`
  public ulong seed;
  public float variability;  // 0..1
  public float body_height_m;
  public GroundPose goal;
  public RestPose start;

  // holostep_plan_request_init: the defaults and the size.
  public static PlanRequest Defaults() {
    PlanRequest r;
    Library.Check(NativeMethods.holostep_plan_request_init(out r));
    return r;
  }
}

// P(step count = i) for i in 0..16 (C: float p_step_count[17]).
[StructLayout(LayoutKind.Sequential)]
public struct StepCountProbabilities {
  public float p0, p1, p2, p3, p4, p5, p6, p7, p8, p9, p10, p11, p12, p13, p14, p15, p16;
  public const int Length = Limits.MaxFootprints + 1;
  public float this[int count] {
    get {
      switch (count) {
        case 0: return p0;
        case 1: return p1;
        case 2: return p2;
        case 3: return p3;
        case 4: return p4;
        case 5: return p5;
        case 6: return p6;
        case 7: return p7;
        case 8: return p8;
        case 9: return p9;
        case 10: return p10;
        case 11: return p11;
        case 12: return p12;
        case 13: return p13;
        case 14: return p14;
        case 15: return p15;
        case 16: return p16;
        default: throw new ArgumentOutOfRangeException("count", count, "a step count is 0..16");
      }
    }
  }
}

// P(strategy) indexed by Strategy (C: float p_strategy[3]).
[StructLayout(LayoutKind.Sequential)]
public struct StrategyProbabilities {
  public float line_of_sight, shortest_path, other;
  public float this[Strategy s] {
    get {
      switch (s) {
        case Strategy.LineOfSight: return line_of_sight;
        case Strategy.ShortestPath: return shortest_path;
        case Strategy.Other: return other;
        default: throw new ArgumentOutOfRangeException("s", s, "not a Strategy");
      }
    }
  }
}

// A plan's choices and the model's probabilities behind them (Plan.Info).
[StructLayout(LayoutKind.Sequential)]
public struct PlanInfo {
  public uint size;
  public Foot starting_foot;
  public int step_count;
  public Strategy strategy;
  public int strategy_from_exemplar;  // 1: Other because the plan follows such an exemplar
  public int extrapolated;            // 1: the goal lies outside the model's data
  public int model_used;              // 0: the rules alone (probabilities are 0/1)
  public Placement placement;
  public int footprint_count;
  public int override_count;
  public float p_left;
  public StepCountProbabilities p_step_count;
  public StrategyProbabilities p_strategy;
  public float duration_s;  // last landing plus the settling time
  public float body_height_m;
  public float variability;
  public ulong seed;
  public RestPose start;
  public RestPose final_pose;
}

// One foot move: the foot lifts at lift_s and lands at `pose` at land_s.
[StructLayout(LayoutKind.Sequential)]
public struct Footprint {
  public Foot foot;
  public StepKind kind;
  public Pivot pivot;
  public GroundPose pose;
  public float lift_s, land_s;
}

// A polygon's vertices, x and y each (C: float vertices_m[8][2]).
[StructLayout(LayoutKind.Sequential)]
public struct PolygonVertices {
  public float x0, y0, x1, y1, x2, y2, x3, y3, x4, y4, x5, y5, x6, y6, x7, y7;
  public const int Length = Limits.MaxPolygonVertices;
  public PolygonVertex this[int i] {
    get {
      switch (i) {
        case 0: return new PolygonVertex(x0, y0);
        case 1: return new PolygonVertex(x1, y1);
        case 2: return new PolygonVertex(x2, y2);
        case 3: return new PolygonVertex(x3, y3);
        case 4: return new PolygonVertex(x4, y4);
        case 5: return new PolygonVertex(x5, y5);
        case 6: return new PolygonVertex(x6, y6);
        case 7: return new PolygonVertex(x7, y7);
        default: throw new ArgumentOutOfRangeException("i", i, "a polygon has 8 vertices at most");
      }
    }
  }
}

// A point on the ground plane (plan ground frame), as PolygonVertices and Obstacle.Polygon take
// it (a C float[2], not a struct of the header).
public struct PolygonVertex {
  public float x_m, y_m;
  public PolygonVertex(float x_m, float y_m) {
    this.x_m = x_m;
    this.y_m = y_m;
  }
}

// An obstacle on the ground in the frame of the request's `start` (Plan.CreateAmongObstacles): a
// circle (radius_m >= 0) or a simple polygon of vertex_count vertices in either winding.
[StructLayout(LayoutKind.Sequential)]
public struct Obstacle {
  public ObstacleShape shape;
  public int vertex_count;  // polygon: 3..Limits.MaxPolygonVertices
  public float x_m, y_m, radius_m;  // circle
  public PolygonVertices vertices_m;

  public static Obstacle Circle(float x_m, float y_m, float radius_m) {
    return new Obstacle { shape = ObstacleShape.Circle, x_m = x_m, y_m = y_m, radius_m = radius_m };
  }
  public static Obstacle Polygon(params PolygonVertex[] vertices) {
    if (vertices == null || vertices.Length > Limits.MaxPolygonVertices) {
      throw new ArgumentException("a polygon has 3 to 8 vertices (fewer: the library refuses it)",
                                  "vertices");
    }
    var f = new float[2 * Limits.MaxPolygonVertices];
    for (int i = 0; i < vertices.Length; ++i) {
      f[2 * i] = vertices[i].x_m;
      f[2 * i + 1] = vertices[i].y_m;
    }
    var v = new PolygonVertices {
      x0 = f[0], y0 = f[1], x1 = f[2], y1 = f[3], x2 = f[4], y2 = f[5], x3 = f[6], y3 = f[7],
      x4 = f[8], y4 = f[9], x5 = f[10], y5 = f[11], x6 = f[12], y6 = f[13], x7 = f[14], y7 = f[15]
    };
    return new Obstacle { shape = ObstacleShape.Polygon, vertex_count = vertices.Length,
                          vertices_m = v };
  }
}

// A choice or limit the planner had to change. `limit` is a static C string of the library.
[StructLayout(LayoutKind.Sequential)]
public struct PlanOverride {
  public OverrideKind what;
  public int requested;  // a count, or a Foot / Strategy value
  public int used;
  public IntPtr limit;
  public string Limit {
    get { return Library.Utf8String(limit); }
  }
}

// ---- characters and poses ----

// A joint's transform relative to its parent joint, glTF node TRS in model-space axes
// (UnityAxes.Local converts to Unity's).
[StructLayout(LayoutKind.Sequential)]
public struct JointTransform {
  public Vec3 translation;
  public Quat rotation;
  public Vec3 scale;
}

// Loading options of a glTF character, as the C struct: the strings are pointers to NUL-terminated
// UTF-8 the caller keeps alive for the call. Character.LoadFile takes CharacterLoadOptions, which
// fills this for it.
[StructLayout(LayoutKind.Sequential)]
public struct CharacterOptions {
  public uint size;
  public float metres_per_unit;  // 0: guessed from the rest height
  public IntPtr skin;            // NULL or "": the skin with legs; else an index or a name
  public IntPtr rig_map_json;    // NULL: legs by joint names; else holostep.rig-map/1 JSON
  public IntPtr layer_clip;      // NULL: none; else the file's animation on the upper body
  public IntPtr base_dir;        // memory loads: where a .gltf's external files are

  public static CharacterOptions Defaults() {
    CharacterOptions o;
    Library.Check(NativeMethods.holostep_character_options_init(out o));
    return o;
  }
}

// One leg's joint indices (C: int32_t legs[2][4] = [foot][hip, knee, ankle, toe]); toe may be -1.
[StructLayout(LayoutKind.Sequential)]
public struct LegJoints {
  public int hip, knee, ankle, toe;
}

[StructLayout(LayoutKind.Sequential)]
public struct LegJointsPair {
  public LegJoints left, right;
  public LegJoints this[Foot f] {
    get { return f == Foot.Left ? left : right; }
  }
}

// What the motion knows about a character (Character.Info). Joint indices follow the file.
[StructLayout(LayoutKind.Sequential)]
public struct CharacterInfo {
  public uint size;
  public int joint_count;
  public int pelvis;
  public int root_motion;  // the joint carrying the ground trajectory, or -1
  public LegJointsPair legs;
  public float rest_height_m;    // standing height above the ground
  public float ground_height_m;  // model-space height of the ground under the rest pose
}

// The motion's tunables (docs/motion.md); start from MotionSettings.Defaults().
[StructLayout(LayoutKind.Sequential)]
public struct MotionSettings {
  public uint size;
  public float swing_height_bh;
  public float pivot_pitch_deg;
  public float weight_shift_s;
  public float sway_fraction;
  public float sway_max_bh;
  public float bob_height_bh;
  public float stepping_crouch_bh;
  public float stance_reach_fraction;
  public float reach_blend_bh;
  public float min_pelvis_height_fraction;
  public float soften_start_fraction;
  public float max_reach_fraction;

  public static MotionSettings Defaults() {
    MotionSettings s;
    Library.Check(NativeMethods.holostep_motion_settings_init(out s));
    return s;
  }
}

[StructLayout(LayoutKind.Sequential)]
public struct FootState {
  public int in_stance;    // 1: pinned at a planned pose
  public int moves_done;   // footprints of this foot that have landed
  public GroundPose pose;  // the foot's reference point (plan ground frame)
  public Vec3 ankle_m;     // the ankle joint's position, model space
}

[StructLayout(LayoutKind.Sequential)]
public struct FootStatePair {
  public FootState left, right;
  public FootState this[Foot f] {
    get { return f == Foot.Left ? left : right; }
  }
}

// Where an agent is in its plan at a time (Agent.State).
[StructLayout(LayoutKind.Sequential)]
public struct AgentState {
  public uint size;
  public int footprints_landed;   // footprints with land_s <= t
  public int swinging_footprint;  // the footprint in the air at t, or -1
  public int finished;            // 1: t >= duration_s
  public float time_s;            // t clamped to [0, duration_s]
  public float duration_s;
  public GroundPose pelvis;  // the plan's pelvis ground trajectory at t
  public FootStatePair feet;
}

// The library's version (Library.Version).
public struct LibraryVersion {
  public uint abi, major, minor, patch;
  public override string ToString() {
    return major + "." + minor + "." + patch + " (ABI " + abi + ")";
  }
}

}  // namespace HoloStep
