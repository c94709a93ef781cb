// A Unity component on the C# binding: plans a repositioning and plays it on the character's
// bones. Put it on the character's root GameObject (the glTF scene, imported by an importer that
// mirrors X, such as UnityGLTF), beside the binding in Assets/Plugins/HoloStep/ and
// libholostep.so in Assets/Plugins/x86_64/. CMake compiles it against a stub of the few UnityEngine
// members it uses (tests/csharp/UnityEngineStub.cs); it has not been run inside Unity here.
using System;
using System.Collections.Generic;
using System.IO;
using HoloStep;
using UnityEngine;

public sealed class HoloStepStepper : MonoBehaviour {
  public string characterFile = "";  // a .glb under StreamingAssets; empty: the built-in mannequin
  public Vector3 goal = new Vector3(0.3f, 0.2f, 90f);  // metres right, metres ahead, degrees left

  Model model;
  Character character;
  Agent agent;
  Transform[] bones;        // the Unity bone of each library joint (null: none of that name)
  JointTransform[] locals;  // the pose, written each frame: no allocation per frame
  float started_s;

  void Start() {
    model = Model.LoadDefault();
    character =
        characterFile.Length == 0
            ? Character.LoadMannequin()
            : Character.LoadFile(Path.Combine(Application.streamingAssetsPath, characterFile));
    var by_name = new Dictionary<string, Transform>();
    foreach (Transform t in GetComponentsInChildren<Transform>()) by_name[t.name] = t;
    bones = new Transform[character.JointCount];
    for (int j = 0; j < bones.Length; ++j)
      by_name.TryGetValue(character.JointName(j), out bones[j]);
    locals = new JointTransform[bones.Length];
    Go(goal);
  }

  // Plans from the rest pose at this GameObject's origin to `to` (x right, y ahead, z degrees).
  public void Go(Vector3 to) {
    PlanRequest request = PlanRequest.Defaults();
    request.body_height_m = character.Info.rest_height_m;
    request.goal = new GroundPose(to.x, to.y, to.z * Mathf.Deg2Rad);
    try {
      using (Plan plan = Plan.Create(model, request)) {
        Agent next = Agent.Create(character, plan);
        if (agent != null) agent.Dispose();
        agent = next;
      }
      started_s = Time.time;
    } catch (HoloStepException e) {  // e.g. Status.PlanGoalTooFar: that is locomotion
      Debug.LogWarning("HoloStep: " + e.Message);
    }
  }

  void Update() {
    if (agent == null) return;
    agent.Evaluate(Time.time - started_s, locals, Span<float>.Empty);
    for (int j = 0; j < bones.Length; ++j) {
      if (bones[j] == null) continue;
      JointTransform l = UnityAxes.Local(locals[j]);  // glTF's right-handed axes to Unity's
      bones[j].localPosition = new Vector3(l.translation.x, l.translation.y, l.translation.z);
      bones[j].localRotation =
          new Quaternion(l.rotation.x, l.rotation.y, l.rotation.z, l.rotation.w);
    }
  }

  void OnDestroy() {
    if (agent != null) agent.Dispose();
    if (character != null) character.Dispose();
    if (model != null) model.Dispose();
  }
}
