#!/usr/bin/env node
// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
import "../dist/cli.js";
