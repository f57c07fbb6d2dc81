# Module crowd: sources are added here as the module grows (see doc/architecture.md).
