// The few UnityEngine members samples/csharp/unity/HoloStepStepper.cs uses, with Unity's names
// and shapes, so that CMake compiles the component (and with it the binding as Unity sees it: no
// unsafe code, no Unity-specific compiler switch). Nothing here runs; Unity's real assembly
// replaces it in a project.
namespace UnityEngine {

public struct Vector3 {
  public float x, y, z;
  public Vector3(float x, float y, float z) {
    this.x = x;
    this.y = y;
    this.z = z;
  }
}

public struct Quaternion {
  public float x, y, z, w;
  public Quaternion(float x, float y, float z, float w) {
    this.x = x;
    this.y = y;
    this.z = z;
    this.w = w;
  }
}

public class Object {
  public string name { get; set; }
}

public class Component : Object {
  public Transform transform {
    get { return null; }
  }
  public T[] GetComponentsInChildren<T>() { return new T[0]; }
}

public class Transform : Component {
  public Vector3 localPosition { get; set; }
  public Quaternion localRotation { get; set; }
  public Vector3 localScale { get; set; }
}

public class Behaviour : Component {}
public class MonoBehaviour : Behaviour {}

public static class Time {
  public static float time {
    get { return 0f; }
  }
}

public static class Mathf { public const float Deg2Rad = 0.0174532924f; }

public static class Debug {
  public static void LogWarning(object message) {}
}

public static class Application {
  public static string streamingAssetsPath {
    get { return ""; }
  }
}

}  // namespace UnityEngine
