// The library's frames to Unity's. HoloStep's model space is the character's glTF scene: metres,
// right-handed, +Y up, +Z the character's rest facing, +X its left. Unity is left-handed: +Y up,
// +Z forward, +X right. Unity's glTF importers bring a file in by mirroring X (UnityGLTF's
// CoordinateSpaceConversionScale is (-1, 1, 1); glTFast does the same), so a bone's transform in
// Unity is the mirror image of the file's: this is that mirror, applied to what the library
// writes, so the poses land on the same bones of the imported character.
//
// The mirror S = diag(-1, 1, 1):
// - a position p becomes S p = (-x, y, z);
// - a rotation R becomes S R S, which is a rotation by the same angle about the axis -S a
//   (conjugating by a reflection flips the handedness of the turn): quaternion (x, y, z, w)
//   becomes (x, -y, -z, w);
// - a 4x4 model matrix M becomes S M S: the entries with exactly one index 0 change sign;
// - a scale is unchanged.
// The plan ground frame (x right, y forward, headings counter-clockwise seen from above) is
// model-space (-x, 0, y), so Unity (x, 0, y); a heading h is a model-space turn by +h about +Y,
// which is Unity's Quaternion.Euler(0, -h in degrees, 0) (Unity's positive yaw is clockwise seen
// from above).
// Each function is its own inverse (S S = I) except the ground ones, which change the kind of
// value. The C# test checks the identities: a converted rotation turns a converted vector where
// the original turns the original, a converted matrix is the product of converted TRS, and the
// reference points of an agent's feet, from its converted ankle and toe joints, are the
// GroundPoint of its footprints.
using System;

namespace HoloStep {

public static class UnityAxes {
  // A model-space position or local translation (glTF) in Unity's axes.
  public static Vec3 Position(Vec3 p) { return new Vec3(-p.x, p.y, p.z); }

  // A model-space or local rotation (glTF quaternion x, y, z, w) in Unity's axes.
  public static Quat Rotation(Quat q) { return new Quat(q.x, -q.y, -q.z, q.w); }

  // A joint's local TRS (Agent.Evaluate's `locals`) for a Unity bone's localPosition,
  // localRotation and localScale.
  public static JointTransform Local(JointTransform t) {
    t.translation = Position(t.translation);
    t.rotation = Rotation(t.rotation);
    return t;
  }

  // Every local TRS of a span, in place.
  public static void Locals(Span<JointTransform> locals) {
    for (int j = 0; j < locals.Length; ++j) locals[j] = Local(locals[j]);
  }

  // Column-major 4x4 model matrices (Agent.Evaluate's `models`, 16 floats each), in place: S M S.
  // Unity's Matrix4x4 is column-major too (m[i] = column i / 4, row i % 4).
  public static void Matrices(Span<float> models) {
    if (models.Length % Limits.MatrixFloats != 0) {
      throw new ArgumentException("models: " + models.Length + " floats, not whole 4x4 matrices",
                                  "models");
    }
    for (int m = 0; m < models.Length; m += Limits.MatrixFloats) {
      // (row 0, columns 1..3) and (rows 1..3, column 0): index = column * 4 + row.
      models[m + 4] = -models[m + 4];
      models[m + 8] = -models[m + 8];
      models[m + 12] = -models[m + 12];
      models[m + 1] = -models[m + 1];
      models[m + 2] = -models[m + 2];
      models[m + 3] = -models[m + 3];
    }
  }

  // A plan ground point (x right, y forward) as a Unity position on the ground plane y = 0 of the
  // character's model space (add CharacterInfo.ground_height_m for a rig whose ground is not 0).
  public static Vec3 GroundPoint(GroundPose p) { return new Vec3(p.x_m, 0.0f, p.y_m); }

  // A plan heading (radians, counter-clockwise seen from above) as Unity's yaw in degrees
  // (Quaternion.Euler(0, yaw, 0), clockwise seen from above).
  public static float YawDegrees(float heading_rad) {
    return (float)(-heading_rad * (180.0 / Math.PI));
  }
}

}  // namespace HoloStep
