// holostep-plan-cs: the plan of a request through the C# binding (plugin/bindings/csharp), the
// same bytes as `holostep plan --request REQUEST.json`.
//
//   mono build/bin/holostep-plan-cs.exe REQUEST.json [REQUEST.json...]
//
// Each request file (docs/c-api.md, "the request JSON") is read as bytes and planned with the
// library's built-in model (Library.PlanJsonUtf8, i.e. holostep_plan_json); its holostep.plan/1
// line goes to stdout as the library wrote it. A request that does not parse or that the planner
// refuses prints the library's message on stderr and no plan; the others are still planned, and
// the exit status is 1 when any failed (2 for a usage error).
using System;
using System.IO;
using HoloStep;

static class PlanCs {
  static int Main(string[] args) {
    if (args.Length == 0 || args[0] == "-h" || args[0] == "--help") {
      Console.Error.WriteLine("usage: holostep-plan-cs REQUEST.json [REQUEST.json...]");
      return 2;
    }
    int failed = 0;
    using (Stream stdout = Console.OpenStandardOutput()) {
      foreach (string path in args) {
        try {
          byte[] plan = Library.PlanJsonUtf8(File.ReadAllBytes(path));
          stdout.Write(plan, 0, plan.Length);
        } catch (HoloStepException e) {  // the request: bad JSON, a bad field, a refusal
          Console.Error.WriteLine("holostep-plan-cs: " + path + ": " + e.Message);
          ++failed;
        } catch (ArgumentException e) {  // a NUL byte inside the request
          Console.Error.WriteLine("holostep-plan-cs: " + path + ": " + e.Message);
          ++failed;
        } catch (IOException e) {
          Console.Error.WriteLine("holostep-plan-cs: " + path + ": cannot read (" + e.Message +
                                  ")");
          ++failed;
        } catch (UnauthorizedAccessException e) {
          Console.Error.WriteLine("holostep-plan-cs: " + path + ": cannot read (" + e.Message +
                                  ")");
          ++failed;
        }
      }
    }
    return failed == 0 ? 0 : 1;
  }
}
