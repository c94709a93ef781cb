/* Mutation-fuzzing driver of holostep_plan_json (scripts/fuzz_readers.py --plan-json): each
 * argument is a file holding one request. Every call must keep the contract whatever the bytes:
 * a status, a message when it fails, *written = the answer's length, a final newline, the NUL
 * when there is room, the same answer on a second call. Exit 0 when every file kept it (refused
 * requests included), 3 naming the file when one broke it; a crash is the fuzzer's to see. */
#include <holostep/holostep.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char* slurp(const char* path) {
  FILE* f = fopen(path, "rb");
  char* text;
  long size;
  if (f == NULL) return NULL;
  if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
    fclose(f);
    return NULL;
  }
  text = (char*)malloc((size_t)size + 1);
  if (text != NULL && fread(text, 1, (size_t)size, f) != (size_t)size) {
    free(text);
    text = NULL;
  }
  if (text != NULL) text[size] = '\0';
  fclose(f);
  return text;
}

static int broken(const char* path, const char* what) {
  fprintf(stderr, "%s: holostep_plan_json broke its contract: %s (%s)\n", path, what,
          holostep_last_error());
  return 3;
}

static int one(const char* path) {
  char small[16];
  char* request = slurp(path);
  char* out;
  size_t needed = 12345, written = 0;
  int status;
  if (request == NULL) {
    fprintf(stderr, "%s: cannot read\n", path);
    return 0;
  }
  status = holostep_plan_json(request, small, sizeof small, &needed);
  if (status == HOLOSTEP_OK) {
    free(request);
    return broken(path, "a plan fit in 16 bytes");
  }
  if (holostep_last_error()[0] == '\0') {
    free(request);
    return broken(path, "a failure without a message");
  }
  if (small[0] != '\0') {
    free(request);
    return broken(path, "out[0] is not NUL after a failure");
  }
  if (status != HOLOSTEP_ERROR_BUFFER_TOO_SMALL) {
    printf("%s: %s\n", path, holostep_status_name(status));
    free(request);
    return 0;
  }
  out = (char*)malloc(needed + 1);
  status = holostep_plan_json(request, out, needed + 1, &written);
  free(request);
  if (status != HOLOSTEP_OK) {
    free(out);
    return broken(path, "the second call with the needed size failed");
  }
  if (written != needed || strlen(out) != written || written == 0 || out[written - 1] != '\n') {
    free(out);
    return broken(path, "length, NUL or final newline");
  }
  printf("%s: ok, %lu bytes\n", path, (unsigned long)written);
  free(out);
  return 0;
}

int main(int argc, char** argv) {
  int i, worst = 0;
  for (i = 1; i < argc; ++i) {
    const int r = one(argv[i]);
    if (r > worst) worst = r;
  }
  return worst;
}
