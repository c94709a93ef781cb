# plugin/: the C ABI over runtime/ (later issue). Nothing to build yet.
