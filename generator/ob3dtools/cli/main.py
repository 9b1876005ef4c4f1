"""The ``ob3d`` command."""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import subprocess
import sys
from collections.abc import Callable, Iterable, Sequence
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ob3dgen.paths import BUILD_DIR, DEFAULT_SCHEMA, GENERATED_DIR, IN_CHECKOUT, REPO_ROOT
from ob3dgen.targets.build import buildable

from ob3dtools.codecs import NAMES as CODEC_NAMES
from ob3dtools.codecs import StaleBuild

from .cliio import EXIT_INVALID, EXIT_OK, EXIT_USAGE, CliIoError, StdoutError, guarded_stdout, output, read_input

if TYPE_CHECKING:
    from ob3dgen.schema.model import Field, Schema, Tag

    from ob3dtools.scene.scene import Scene

# The loader (and jsonschema under it) is imported by the commands that read a
# schema, not at start: decode, encode and convert of a file need none of it.


def display_name(path: Path) -> str:
    """The schema's name in messages and headers: repo-relative, never absolute."""
    resolved = path.resolve()
    if resolved == DEFAULT_SCHEMA.resolve():
        return "schema/ob3d.yaml"  # the same name, installed or in a checkout
    try:
        return resolved.relative_to(REPO_ROOT).as_posix()
    except ValueError:
        return path.name


@cache
def _bundled() -> Schema:
    """The toolkit's own schema, loaded once per command (the tools on files read it)."""
    return _load(DEFAULT_SCHEMA)


def _load(path: Path, extensions: list[str] | None = None) -> Schema:
    from ob3dgen.schema.loader import load_schema

    exts = [Path(e) for e in extensions or []]
    return load_schema(path, display_name(path), exts, [display_name(e) for e in exts])


# ---------------------------------------------------------------- schema check


def cmd_schema_check(args: argparse.Namespace) -> int:
    from ob3dgen.schema.loader import SchemaError

    path = Path(args.file)
    try:
        schema = _load(path, args.extension)
    except SchemaError as exc:
        for issue in exc.issues:
            print(issue, file=sys.stderr)
        print(f"{display_name(path)}: {len(exc.issues)} problem(s)", file=sys.stderr)
        return 1
    print(
        f"{display_name(path)}: schema {schema.info.name} version {schema.info.version} is valid: "
        f"{len(schema.chunks)} chunks, {len(schema.tags)} tags, {len(schema.enums)} enums and flag sets, "
        f"{len(schema.errata)} errata"
    )
    return 0


# ---------------------------------------------------------------- schema bump


def cmd_schema_bump(args: argparse.Namespace) -> int:
    """Raise the version in the schema's own text, then load it: a bump that
    leaves the schema invalid writes nothing."""
    import datetime

    from ob3dgen.schema.bump import BumpError, bump
    from ob3dgen.schema.loader import SchemaError, load_schema

    path = Path(args.file)
    text = read_input(str(path)).decode("utf-8", errors="replace")
    date = args.date or datetime.date.today().isoformat()
    try:
        done = bump(text, revision=args.revision, summary=args.summary, errata=args.erratum or [], date=date)
    except BumpError as exc:
        print(f"ob3d schema bump: {display_name(path)}: {exc}", file=sys.stderr)
        return EXIT_INVALID
    scratch = path.with_name(f".{path.name}.bump")
    try:
        scratch.write_text(done.text, encoding="utf-8")
        load_schema(scratch, display_name(path))
    except SchemaError as exc:
        for issue in exc.issues:
            print(issue, file=sys.stderr)
        print(f"ob3d schema bump: {display_name(path)} left as it was", file=sys.stderr)
        return EXIT_INVALID
    except OSError as exc:
        raise CliIoError(str(scratch), "write", exc) from None
    finally:
        with contextlib.suppress(OSError):
            scratch.unlink()
    with output(str(path)) as out:
        out.write(done.text.encode("utf-8"))
    print(f"{display_name(path)}: version {done.old_version} -> {done.new_version}")
    return EXIT_OK


# ---------------------------------------------------------------- schema plan


def cmd_schema_plan(args: argparse.Namespace) -> int:
    from ob3dgen.ir.publish import plan_data, plan_lines
    from ob3dgen.schema.loader import SchemaError

    path = Path(args.file)
    try:
        schema = _load(path, args.extension)
    except SchemaError as exc:
        for issue in exc.issues:
            print(issue, file=sys.stderr)
        print(f"{display_name(path)}: {len(exc.issues)} problem(s)", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(plan_data(schema), indent=1))
    else:
        for line in plan_lines(schema):
            print(line)
    return 0


# ---------------------------------------------------------------- schema diff


def cmd_schema_diff(args: argparse.Namespace) -> int:
    from ob3dgen.schema.diff import BREAKING, diff, version_verdict
    from ob3dgen.schema.loader import SchemaError

    base = Path(args.base) if args.base else DEFAULT_SCHEMA
    sides = [Path(args.old), Path(args.new)]
    is_ext = [_is_extension(p) for p in sides]
    try:
        old, new = (_load(base, [str(p)]) if e else _load(p) for p, e in zip(sides, is_ext, strict=True))
    except SchemaError as exc:
        print(exc, file=sys.stderr)
        return 2
    changes = diff(old, new)
    breaking = sum(c.klass == BREAKING for c in changes)
    if all(is_ext):  # two versions of one extension: its own version is the one to bump
        versions = [s.extensions[-1].version for s in (old, new)]
        what, major, minor = f"extension {new.extensions[-1].name}", "major version", "minor version"
    else:
        versions, what, major, minor = [old.info.version, new.info.version], "schema", "revision", "errata level"
    refused = version_verdict(changes, versions[0], versions[1], what, major, minor)
    if args.json:
        report = {"breaking": breaking, "versions": versions, "refused": refused}
        print(json.dumps({**report, "changes": [c.as_json() for c in changes]}, indent=1))
    else:
        for c in changes:
            print(c)
        counts = {k: sum(c.klass == k for c in changes) for k in ("breaking", "meaning", "compatible")}
        print(f"{len(changes)} changes: {counts['breaking']} breaking, {counts['meaning']} meaning only, "
              f"{counts['compatible']} compatible")
    if refused:
        print(refused, file=sys.stderr)
        return 1
    return 0


def _is_extension(path: Path) -> bool:
    """Whether a schema file is an extension schema (it starts from `extension:`)."""
    import yaml

    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return False  # the loader reports it
    return isinstance(doc, dict) and "extension" in doc


# ---------------------------------------------------------------- tags


def size_rule(f: Field) -> str:
    """How many elements a field holds, in words."""
    if f.count is None:
        return "1"
    c = f.count
    if c.kind == "fixed":
        return str(c.value)
    if c.kind == "length":
        return c.field if c.factor == 1 else f"{c.field} * {c.factor}"
    return c.source


def field_info(f: Field) -> dict[str, Any]:
    info: dict[str, Any] = {"name": f.name, "type": f.type.name, "count": size_rule(f)}
    if f.length_of:
        info["length_of"] = f.length_of
        if f.length_shared:
            info["also_sizes"] = [other for other, _ in f.length_shared]
    if f.text:
        info["text"] = True
    if f.enum or f.flags:
        info["enum" if f.enum else "flags"] = f.enum or f.flags
    if f.ref:
        info["ref"] = f.ref.chunk + (f".{f.ref.key}" if f.ref.key else "")
    return info


def tag_info(schema: Schema, t: Tag) -> dict[str, Any]:
    context = sorted({s for f in t.fields if f.count and f.count.kind == "context" for s in f.count.state})
    return {
        "name": t.name,
        "value": f"0x{t.value:08X}",
        "base": t.base,
        "offset": t.offset,
        "chunks": list(t.chunks),
        "fields": [field_info(f) for f in t.fields],
        "size_rule": "context: " + ", ".join(f"ctx.{s}" for s in context)
        if context
        else ("variable" if any(f.count and f.count.kind == "length" for f in t.fields) else "fixed"),
        "min_size": t.min_size,
        "doc": t.doc,
        "errata": list(t.errata),
    }


def _find_tag(schema: Schema, key: str) -> Tag | None:
    try:
        return schema.tag(int(key, 0))
    except ValueError:
        pass
    except KeyError:
        return None
    for t in schema.tags:
        if t.name.lower() == key.lower():
            return t
    return None


def cmd_tags(args: argparse.Namespace) -> int:
    schema = _load(Path(args.schema), args.extension)
    tags = list(schema.tags)
    if args.key:
        found = _find_tag(schema, args.key)
        if found is None:
            print(f"no tag {args.key!r} in {display_name(Path(args.schema))}", file=sys.stderr)
            return 1
        tags = [found]
    if args.json:
        out: Any = [tag_info(schema, t) for t in tags]
        print(json.dumps(out[0] if args.key else out, indent=2))
        return 0
    for t in tags:
        info = tag_info(schema, t)
        layout = (
            "; ".join(
                f"{f['type']} {f['name']}" + (f"[{f['count']}]" if f["count"] != "1" else "") for f in info["fields"]
            )
            or "(no data)"
        )
        chunks = ",".join(t.chunks) or "-"
        print(f"{info['value']}  {t.name:<24} {t.base}+{t.offset:<3} {chunks:<15} {layout}  [{info['size_rule']}]")
    return 0


# ---------------------------------------------------------------- generate


def _checkout_docs(schema: Schema) -> dict[Path, str]:
    """The checkout's docs that hold text made from the schema: the key tables
    of docs/ob3d-json.md, docs/messages.md and the schema's version where
    README.md and docs/ name it, by path, as they should read."""
    from ob3dgen.catalog.catalog import markdown
    from ob3dgen.site.docversions import mentions, prose, stamped
    from ob3dgen.site.jsonkeys import rewritten

    docs = REPO_ROOT / "docs"
    out: dict[Path, str] = {}
    if (docs / "ob3d-json.md").is_file():
        out[docs / "ob3d-json.md"] = rewritten(docs / "ob3d-json.md", schema)
    if (docs / "messages.md").is_file():
        out[docs / "messages.md"] = markdown(schema)
    for path in prose(REPO_ROOT):  # the schema's version where the prose names it
        text = out.get(path, path.read_text(encoding="utf-8"))
        if mentions(text):
            out[path] = stamped(text, schema)
    return out


def cmd_generate(args: argparse.Namespace) -> int:
    from ob3dgen import generate
    from ob3dgen.schema.loader import SchemaError

    schema_path = Path(args.schema)
    if args.out is None:
        if not IN_CHECKOUT:
            print("ob3d generate: give --out DIR (generated/ is the default only in a checkout)", file=sys.stderr)
            return EXIT_USAGE
        args.out = str(GENERATED_DIR)
    if args.extension and Path(args.out).resolve() == GENERATED_DIR.resolve():
        print("generated/ holds the base schema's codecs; give --out DIR for base + extensions", file=sys.stderr)
        return 2
    try:
        schema = _load(schema_path, args.extension)
    except SchemaError as exc:
        print(exc, file=sys.stderr)
        return 1
    every = generate.emitters() + generate.exporters()
    unknown = sorted(set(args.target or ()) - {e.name for e in every})
    if unknown:
        print(f"no target {', '.join(unknown)}: the targets are {', '.join(e.name for e in every)}", file=sys.stderr)
        return 2
    targets = [e for e in every if not args.target or e.name in args.target]
    try:
        files = generate.render(schema, targets)
    except RuntimeError as exc:  # a formatter refused what a template made: the generator's fault, said in a line
        first = str(exc).strip().splitlines()[:2]
        print(f"ob3d generate: {' '.join(first)} (a generator bug: please report it with the schema)", file=sys.stderr)
        return EXIT_INVALID
    out = Path(args.out)
    docs = _checkout_docs(schema) if out.resolve() == GENERATED_DIR.resolve() and not args.target else {}
    if args.check:
        drift = generate.check(files, out)
        for d in drift:
            print(d, file=sys.stderr)
        stale_docs = [p for p, text in docs.items() if p.read_text(encoding="utf-8") != text]
        for p in stale_docs:
            print(f"stale: {p.relative_to(REPO_ROOT)}", file=sys.stderr)
        if drift or stale_docs:
            print(f"generated/ is out of date: {len(drift) + len(stale_docs)} file(s); run `ob3d generate`",
                  file=sys.stderr)  # fmt: skip
            return 1
        print(f"generated/ is up to date: {len(files)} files from {display_name(schema_path)}")
        return 0
    done = generate.write(files, out)
    changed = done.written
    for p, text in docs.items():  # the docs' tables made from the schema, in step with the code
        if p.read_text(encoding="utf-8") != text:
            p.write_text(text, encoding="utf-8")
            changed.append(p.relative_to(REPO_ROOT))
    for rel in changed:
        print(f"wrote {rel}")
    for rel in done.removed:
        print(f"removed {rel} (an earlier ob3d generate wrote it; no target makes it now)")
    for rel in done.left:
        print(f"left {rel} as it is: ob3d generate did not write it", file=sys.stderr)
    removed = f", {len(done.removed)} removed" if done.removed else ""
    print(f"{len(changed)} of {len(files) + len(docs)} files changed{removed}")
    if args.extension:
        from ob3dgen.site.build import build

        written, missing = build(schema, out / "docs")
        if missing:
            print(f"ob3d generate: warning: the reference's inspector has no codec: {missing}", file=sys.stderr)
        print(f"reference for {schema.source_name}: {len(written)} files in {out / 'docs'}")
    return 0


# ---------------------------------------------------------------- refresh


def cmd_refresh(args: argparse.Namespace) -> int:
    """What is made by running the built tools, after `ob3d generate` and
    `ob3d build` (docs/revisions.md): the conformance corpus, the example
    readers' failure lists, and the docs' worked examples."""
    from ob3d_conformance.examplereaders import EXAMPLE_READERS

    from ob3dtools import docexamples

    if not IN_CHECKOUT:
        print("ob3d refresh: rewrites files of a checkout; run it in one", file=sys.stderr)
        return EXIT_USAGE
    steps = [[sys.executable, "-m", "ob3d_conformance.corpus"]]
    steps += [[sys.executable, "-m", "ob3dtools.cli", "conformance", *r.argv(), "--update-failure-list"]
              for r in EXAMPLE_READERS]  # fmt: skip
    for argv in steps:
        done = subprocess.run(argv, cwd=REPO_ROOT, capture_output=True, text=True)
        last = (done.stdout.strip().splitlines() or [""])[-1]
        if done.returncode != 0:
            print(f"ob3d refresh: {' '.join(argv[1:4])} failed: {done.stderr.strip() or last}", file=sys.stderr)
            return EXIT_INVALID
        print(last)
    for page in docexamples.pages(REPO_ROOT):
        try:
            text = docexamples.refreshed(page, REPO_ROOT)
        except subprocess.TimeoutExpired as exc:
            print(f"ob3d refresh: {page.name}: `{exc.cmd[-1]}` ran past {exc.timeout:.0f} s; page left as it was",
                  file=sys.stderr)  # fmt: skip
            return EXIT_INVALID
        if text != page.read_text(encoding="utf-8"):
            with output(str(page)) as out:
                out.write(text.encode("utf-8"))
            print(f"wrote {page.relative_to(REPO_ROOT)}: its examples' output as the tools print it now")
    return EXIT_OK


# ---------------------------------------------------------------- codecs


def cmd_decode(args: argparse.Namespace) -> int:
    from ob3dtools.codecs import PROGRAMS, codec

    if args.stream:
        # one record at a time, the text written as it is made: an error ends it early, exit 1
        if args.lenient:
            print("ob3d decode: --stream decodes strictly", file=sys.stderr)
            return EXIT_USAGE
        if args.codec != "python":
            return subprocess.call([str(PROGRAMS[args.codec]), "stream", args.file])
        import ob3d

        pending: list[str] = []
        size = 0
        try:
            source = sys.stdin.buffer if args.file == "-" else args.file
            for piece in ob3d.stream_to_json(ob3d.stream(source)):
                pending.append(piece)
                size += len(piece)
                if size > 1 << 16:  # out in 64 KiB pieces, as the C and Rust CLIs write it
                    sys.stdout.write("".join(pending))
                    pending, size = [], 0
        except ob3d.Ob3dError as exc:
            print(exc, file=sys.stderr)
            return EXIT_INVALID
        except OSError as exc:
            raise CliIoError(args.file, "read", exc) from None
        sys.stdout.write("".join(pending))
        return EXIT_OK
    data = read_input(args.file)
    ok, text = codec(args.codec).decode(data, lenient=args.lenient)
    if not ok:
        print(text, file=sys.stderr)
        return EXIT_INVALID
    sys.stdout.write(text)
    return EXIT_OK


def cmd_iff(args: argparse.Namespace) -> int:
    from ob3dtools.inspect import iff

    data = read_input(args.file)
    walked = iff.walk(data, _load(Path(args.schema), args.extension))
    if args.json:
        root = walked.root.as_json() if walked.root else None
        print(json.dumps({"root": root, "defect": str(walked.defect) if walked.defect else None}, indent=1))
    elif walked.root is not None:
        sys.stdout.write("".join(line + "\n" for line in iff.lines(walked.root)))
    if walked.defect is not None:
        print(walked.defect, file=sys.stderr)
        return EXIT_INVALID
    return EXIT_OK


def _print_lines(path: str, lines: Callable[[bytes], Iterable[str]]) -> int:
    """Print what ``lines`` makes of a file, or the codec's one error line (exit 1)."""
    import ob3d

    data = read_input(path)
    try:
        text = "".join(line + "\n" for line in lines(data))
    except ob3d.Ob3dError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    sys.stdout.write(text)
    return EXIT_OK


def cmd_show(args: argparse.Namespace) -> int:
    from ob3dtools.inspect.show import show

    # auto: a terminal, unless NO_COLOR is set to anything (no-color.org)
    colour = args.color == "always" or (args.color == "auto" and sys.stdout.isatty() and not os.environ.get("NO_COLOR"))
    return _print_lines(args.file, lambda data: show(_bundled(), data, args.offsets, colour))


def cmd_validate(args: argparse.Namespace) -> int:
    import ob3d

    from ob3dtools.inspect.validate import ERROR, concerns, findings_of_lines, validate

    data = read_input(args.file)
    try:
        doc = ob3d.decode(data)
        if args.codec == "reference":
            found = [f.as_json() for f in validate(_bundled(), data)]
        elif args.codec == "python":
            found = [{k: getattr(f, k) for k in ("severity", "rule", "offset", "path", "message")}
                     for f in ob3d.validate(doc)]  # fmt: skip
        else:
            from ob3dtools.codecs import PROGRAMS

            done = subprocess.run([str(PROGRAMS[args.codec]), "validate", "-"], input=data, capture_output=True)
            if done.returncode not in (EXIT_OK, EXIT_INVALID):
                sys.stderr.write(done.stderr.decode("utf-8", "replace"))
                return done.returncode
            found = findings_of_lines(done.stdout.decode("utf-8"))
    except ob3d.Ob3dError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    errors = sum(f["severity"] == ERROR for f in found)
    if args.json:
        shown = [{**f, **concerns(doc, str(f["path"]))} for f in found]
        print(json.dumps({"errors": errors, "findings": shown}, indent=1))
    else:
        sys.stdout.write("".join(line_of(f) + "\n" for f in found))
        sys.stdout.flush()  # a failed write is the one line said, before the summary would be
        print(f"{errors} error(s), {len(found) - errors} warning(s)", file=sys.stderr)
    return EXIT_INVALID if errors else EXIT_OK


def line_of(finding: dict[str, object]) -> str:
    from ob3dgen.catalog.catalog import finding_forms

    from ob3dtools.inspect.validate import fill

    return fill(finding_forms()["line"], **{k: str(v) for k, v in finding.items()})


_FORMATS = {".obj": "obj", ".ob3d": "ob3d", ".iff": "ob3d", ".gltf": "gltf", ".glb": "glb"}


def cmd_convert(args: argparse.Namespace) -> int:
    import ob3d

    from ob3dtools.scene import gltf, obj, scene, sceneio

    kinds = []
    for path, given in ((args.input, args.source), (args.output, args.to)):
        kind = given or _FORMATS.get(Path(path).suffix.lower())
        if kind is None:
            print(f"ob3d convert: cannot tell the format of {path}: give --from or --to", file=sys.stderr)
            return EXIT_USAGE
        kinds.append(kind)
    data = read_input(args.input)
    try:
        mesh = _read_mesh(kinds[0], args.input, data)
    except (obj.ObjError, gltf.GltfError, ob3d.Ob3dError) as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    made_by = f"ob3d convert, from {Path(args.input).name}"
    if kinds[1] == "ob3d":
        try:
            written = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(_bundled(), mesh, args.float)))
        except ob3d.Ob3dError as exc:  # what OB3D cannot hold, such as a name of 70,000 bytes
            print(f"ob3d convert: {exc}", file=sys.stderr)
            return EXIT_INVALID
    elif kinds[1] in ("gltf", "glb"):
        try:
            written = gltf.write_gltf(mesh, kinds[1] == "glb", made_by)
        except ValueError as exc:  # what glTF cannot hold, such as a NaN coordinate
            print(f"ob3d convert: {exc}", file=sys.stderr)
            return EXIT_INVALID
    else:
        return _write_obj(args, mesh, f"converted by {made_by}")
    with output(args.output) as f:
        f.write(written)
    for line in scene.report(mesh):
        print(f"ob3d convert: {line}", file=sys.stderr)
    return EXIT_OK


def _write_obj(args: argparse.Namespace, mesh: Scene, header: str) -> int:
    """The OBJ a line at a time (clones expand as they are written), and its material library
    beside it: each to a temporary file, the library put in place first (an OBJ never names a
    library that is not there), and neither if either fails."""
    from ob3dtools.scene import obj, scene

    library = Path(args.output).with_suffix(".mtl") if args.output != "-" and mesh.materials else None
    if library is not None and _same_file(library, args.output, args.input):
        which = "output" if _same_file(library, args.output) else "input"
        print(f"ob3d convert: the material library {library} would replace the {which} itself: "
              "give the OBJ a name ending in .obj", file=sys.stderr)  # fmt: skip
        return EXIT_USAGE
    with contextlib.ExitStack() as files:  # left in reverse: the library is put in place first
        f = files.enter_context(output(args.output))
        if library is not None:
            files.enter_context(output(str(library))).write(obj.write_mtl(mesh.materials, header, mesh).encode())
        for line in obj.obj_lines(mesh, header, library.name if library else None):
            f.write(line.encode())
    for line in scene.report(mesh):
        print(f"ob3d convert: {line}", file=sys.stderr)
    return EXIT_OK


def _same_file(path: Path, *others: str) -> bool:
    """Whether ``path`` is one of ``others`` (by name or, for files there, by inode)."""
    for other in others:
        if other == "-":
            continue
        try:
            if path.resolve() == Path(other).resolve() or (path.exists() and path.samefile(other)):
                return True
        except OSError:
            continue
    return False


def cmd_blender(args: argparse.Namespace) -> int:
    """The Blender extension's zip (docs/blender.md), from the toolkit's schema and the codec it has."""
    import ob3d
    import ob3d.schema

    from ob3dtools.blender import package

    try:
        name, data = package.build(_bundled(), Path(ob3d.__file__).parent, ob3d.__version__, ob3d.schema.SCHEMA_DIGEST)
    except package.PackageError as exc:
        print(f"ob3d blender: {exc}", file=sys.stderr)
        return EXIT_USAGE
    out = Path(args.out) / name
    Path(args.out).mkdir(parents=True, exist_ok=True)
    with output(str(out)) as f:
        f.write(data)
    print(out)
    return EXIT_OK


def cmd_info(args: argparse.Namespace) -> int:
    from ob3dtools.inspect.info import info

    return _print_lines(args.file, lambda data: info(_bundled(), data, args.file))


def _read_mesh(kind: str, path: str, data: bytes) -> Scene:
    """The vertices, polygons and nodes of a model file; raises its format's error."""
    import ob3d

    from ob3dtools.scene import gltf, obj, sceneio

    if kind == "obj":
        return obj.read_obj(data.decode("utf-8", errors="replace"), path)
    if kind in ("gltf", "glb"):
        return gltf.read_gltf(Path(path), data)
    return sceneio.doc_to_scene(_bundled(), ob3d.decode(data))


def cmd_preview(args: argparse.Namespace) -> int:
    import ob3d

    from ob3dtools.scene import obj, preview

    data = read_input(args.file)
    kind = "obj" if Path(args.file).suffix.lower() == ".obj" else "ob3d"
    try:
        mesh = _read_mesh(kind, args.file, data)
    except (obj.ObjError, ob3d.Ob3dError) as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    if not mesh.faces:
        print(f"ob3d preview: {args.file} has no polygons to draw", file=sys.stderr)
        return EXIT_INVALID
    picture = preview.png(preview.render(mesh, args.size, args.size, args.view))
    with output(args.output) as f:
        f.write(picture)
    return EXIT_OK


def preview_sizes() -> range:
    from ob3dtools.scene.preview import SIZES

    return SIZES


def _picture_size(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number of pixels") from None
    if n not in preview_sizes():
        raise argparse.ArgumentTypeError(f"{n} pixels: a side is {preview_sizes().start} to {preview_sizes().stop - 1}")
    return n


def cmd_copy(args: argparse.Namespace) -> int:
    from ob3dtools.codecs import PROGRAMS

    if args.codec != "python":
        return subprocess.call([str(PROGRAMS[args.codec]), "restream", args.input, args.output])
    import ob3d

    try:
        source = sys.stdin.buffer if args.input == "-" else args.input
        with output(args.output) as out:
            ob3d.copy(source, out)
    except ob3d.Ob3dError as exc:
        print(exc, file=sys.stderr)
        return EXIT_INVALID
    except OSError as exc:
        raise CliIoError(args.input, "read", exc) from None
    return EXIT_OK


def cmd_encode(args: argparse.Namespace) -> int:
    from ob3dtools.codecs import codec

    text = read_input(args.file)
    ok, data, message = codec(args.codec).encode(text)
    if not ok:
        print(message, file=sys.stderr)
        return EXIT_INVALID
    with output(args.output) as out:
        out.write(data)
    return EXIT_OK


def cmd_build(args: argparse.Namespace) -> int:
    from ob3dgen.targets.build import build

    def say(line: str) -> None:
        print(line, flush=True)

    try:
        build(Path(args.dir), strict=not args.no_werror, tests=args.test, only=args.target or (), say=say,
              into=Path(args.into) if args.into else None, sanitized=args.sanitized, skip_missing=args.skip_missing)
    except RuntimeError as exc:
        print(f"ob3d build: {exc}", file=sys.stderr)
        return EXIT_INVALID
    return EXIT_OK


def cmd_conformance(args: argparse.Namespace) -> int:
    from ob3d_conformance.runner import run_cli

    if args.generated:
        from ob3d_conformance.generated import NAMES, run_generated

        names = NAMES if args.codec in (None, "all") else (args.codec,)
        schema = _load(Path(args.schema))
        return int(run_generated(Path(args.generated), schema, names, args.examples or (10000 if args.deep else 300)))

    if not (args.reader or args.writer or args.testee or args.codec):
        print("name what to test: --reader, --writer, --testee or --codec", file=sys.stderr)
        return 2
    examples = args.examples or (10000 if args.deep else 300)
    failure_list = Path(args.failure_list) if args.failure_list else None
    junit = Path(args.junit) if args.junit else None
    if args.update_failure_list and failure_list is None:
        print("ob3d conformance: --update-failure-list needs --failure-list FILE", file=sys.stderr)
        return EXIT_USAGE
    update = args.update_failure_list
    return int(run_cli(args.reader, args.writer, args.testee, args.codec, failure_list, junit, examples, update))


def cmd_sweep(args: argparse.Namespace) -> int:
    if args.tools:
        from ob3dtools import toolsweep

        kinds = tuple(k for k in (args.kinds or ",".join(toolsweep.KINDS)).split(",") if k)
        unknown = sorted(set(kinds) - set(toolsweep.KINDS))
        if unknown:
            print(f"ob3d sweep --tools: no kind {', '.join(unknown)}: the kinds are {', '.join(toolsweep.KINDS)}",
                  file=sys.stderr)  # fmt: skip
            return EXIT_USAGE
        return toolsweep.main(args.sample, kinds, args.show)
    from ob3d_conformance import sweeps

    argv = ["--codec", args.codec, "--sample", str(args.sample), "--show", str(args.show)]
    return int(sweeps.main(argv + (["--kinds", args.kinds] if args.kinds else [])))


def cmd_fuzz(args: argparse.Namespace) -> int:
    from ob3d_conformance import fuzz

    return int(fuzz.run(args.codec, args.seconds, args.runs, Path(args.work)))


def cmd_docs(args: argparse.Namespace) -> int:
    from ob3dgen.site.build import build

    schema = _load(Path(args.schema), args.extension)
    if args.messages:
        from ob3dgen.catalog.catalog import markdown

        target = Path(args.messages)
        text = markdown(schema)
        same = target.exists() and target.read_text(encoding="utf-8") == text
        if not same:
            target.write_text(text, encoding="utf-8")
        print(f"{args.messages}: message catalog {'already up to date' if same else 'written'}")
        return EXIT_OK
    if args.json_keys:
        from ob3dgen.site.jsonkeys import rewrite

        rewritten = rewrite(Path(args.json_keys), schema)
        print(f"{args.json_keys}: key tables {'rewritten' if rewritten else 'already up to date'}")
        return EXIT_OK
    from ob3d_conformance.handmade import REFERENCE_EXAMPLES
    from ob3dgen.site.build import corpus_examples, corpus_item_examples, source_text

    if args.out is None:
        if not IN_CHECKOUT:
            print("ob3d docs: give --out DIR (build/docs is the default only in a checkout)", file=sys.stderr)
            return EXIT_USAGE
        args.out = str(BUILD_DIR / "docs")
    examples = corpus_examples(REFERENCE_EXAMPLES, schema.container.form_type)
    changed, missing = build(schema, Path(args.out), examples, source_text(schema), corpus_item_examples(schema))
    if missing:
        # the site is still worth having: every page but the inspector works without it
        print(f"ob3d docs: warning: the inspector has no codec: {missing}", file=sys.stderr)
    print(f"{len(changed)} files written to {args.out}; open {Path(args.out) / 'index.html'}")
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    from ob3dtools.bench import harness

    if args.file:
        return bench_file(args)
    codecs = args.codec or [*CODEC_NAMES, "python-pure", "oracle", *harness.peers()]
    sizes = [int(s) for s in args.sizes.split(",")]
    stream_sizes = [int(s) for s in args.stream_sizes.split(",") if s]
    try:
        harness.run(codecs, sizes, args.rich, args.repeat, Path(args.out), stream_sizes)
    except harness.BenchError as exc:
        print(f"ob3d bench: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print((Path(args.out) / "results.md").read_text())
    return 0


def bench_file(args: argparse.Namespace) -> int:
    """`ob3d bench --file F`: each --codec on F in turn, side by side in one run, a line (or JSON line) each."""
    from ob3dtools.bench import harness

    codecs = list(dict.fromkeys(args.codec or ["python"]))
    for codec in codecs:
        if args.op != "decode" and codec in harness.DECODE_ONLY:
            print(f"{codec} only decodes: --op decode", file=sys.stderr)
            return EXIT_USAGE
        if args.op == "view" and codec not in harness.VIEW_CODECS:
            print(f"{codec} has no view; the codecs with one: {', '.join(harness.VIEW_CODECS)}", file=sys.stderr)
            return EXIT_USAGE
    if args.repeat < 1:
        print("ob3d bench: --repeat must be at least 1", file=sys.stderr)
        return EXIT_USAGE
    path = Path(args.file)
    try:
        path.open("rb").close()  # the codecs' programs would each say so: say it once, as every command does
    except OSError as exc:
        raise CliIoError(args.file, "read", exc) from None
    copy = harness.restream_copy(path)
    if args.op == "restream" and copy.exists():
        print(f"ob3d bench: restream writes {copy} and removes it, and a file of that name is there; "
              "move it away first", file=sys.stderr)
        return EXIT_USAGE
    for codec in codecs:
        try:
            if args.op == "restream":  # writes FILE.copy, checks it is FILE, and removes it
                m = harness.measure_restream(codec, path, args.repeat)
            else:
                m = harness.measure(codec, path, args.op, args.repeat)
        except harness.BenchError as exc:
            print(f"ob3d bench: {exc}", file=sys.stderr)
            return EXIT_INVALID
        result = {"codec": codec, "op": args.op, "median_s": m.median, "min_s": m.best, "bytes": m.bytes,
                  "peak_rss_mib": m.peak_rss_mib}
        print(json.dumps(result) if args.json else
              f"{codec} {args.op} {m.bytes} bytes: median {m.median:.4f} s, min {m.best:.4f} s, "
              f"{m.mb_per_s:.1f} MB/s, peak {m.peak_rss_mib:.1f} MiB", flush=True)
    return 0


def version_text() -> str:
    """The toolkit's version, the schema's, and the codec's."""
    from ob3dgen import __version__

    try:
        import ob3d
    except Exception as exc:  # a broken generated package must not stop the generator that mends it
        return f"ob3d {__version__} (ob3d-toolkit), Python codec not importable: {exc}"
    schema = f"{ob3d.SCHEMA_NAME} {ob3d.SCHEMA_VERSION}"
    accelerated = " (accelerated)" if getattr(ob3d, "ACCELERATED", False) else ""
    return f"ob3d {__version__} (ob3d-toolkit), schema {schema}, Python codec {ob3d.__version__}{accelerated}"


class _VersionAction(argparse.Action):
    """--version, worked out only when asked: the generated codec is imported
    then, not on every run (``ob3d generate`` must run while it is stale)."""

    def __init__(self, option_strings: list[str], dest: str = argparse.SUPPRESS, help: str | None = None) -> None:
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS, help=help)

    def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
        print(version_text())
        parser.exit()


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="ob3d",
        description="The ob3d toolkit for FORM OB3D (--version names the schema's revision and errata level).",
        epilog="Exit status: 0 done, 1 an invalid file or document, 2 a usage or I/O error (docs/cli.md).",
    )
    p.add_argument("--version", action=_VersionAction, help="show the toolkit's, the schema's and the codec's versions")
    sub = p.add_subparsers(dest="command", required=True)

    schema = sub.add_parser("schema", help="work with schema files")
    ssub = schema.add_subparsers(dest="schema_command", required=True)
    chk = ssub.add_parser("check", help="validate a schema; exit 1 with located errors")
    chk.add_argument("file", nargs="?", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    chk.add_argument("--extension", action="append", metavar="FILE", help="an extension schema (repeatable)")
    chk.set_defaults(func=cmd_schema_check)

    sbump = ssub.add_parser("bump", help="raise the version (revision or errata level) and add its history entry")
    sbump.add_argument("file", nargs="?", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    level = sbump.add_mutually_exclusive_group(required=True)
    level.add_argument("--revision", action="store_true", help="a breaking change: raise the revision")
    level.add_argument("--errata-level", action="store_true", help="no breaking change: raise the errata level only")
    sbump.add_argument("--summary", required=True, help="what the version brings (the history entry)")
    sbump.add_argument("--erratum", action="append", metavar="RID", help="an erratum the version brings (repeatable)")
    sbump.add_argument("--date", metavar="YYYY-MM-DD", help="the entry's date (default: today)")
    sbump.set_defaults(func=cmd_schema_bump)

    splan = ssub.add_parser("plan", help="the plan every target renders: each field's decode, encode and JSON steps")
    splan.add_argument("file", nargs="?", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    splan.add_argument("--extension", action="append", metavar="FILE", help="an extension schema (repeatable)")
    splan.add_argument("--json", action="store_true", help="as JSON, for generators of other languages (docs/plan.md)")
    splan.set_defaults(func=cmd_schema_plan)

    sdiff = ssub.add_parser("diff", help="classify the differences of two schemas; exit 1 if one breaks unversioned")
    sdiff.add_argument("old", help="the earlier schema")
    sdiff.add_argument("new", help="the later schema")
    sdiff.add_argument("--json", action="store_true", help="the changes as JSON")
    sdiff.add_argument("--base", metavar="SCHEMA",
                       help="for extension files: the base schema they extend (default: the bundled schema)")
    sdiff.set_defaults(func=cmd_schema_diff)

    tags = sub.add_parser("tags", help="list tags, or look one up by name or value")
    tags.add_argument("key", nargs="?", help="a tag name (ATTR_Diffuse) or value (0x00080001)")
    tags.add_argument("--json", action="store_true", help="as JSON")
    tags.add_argument("--schema", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    tags.add_argument("--extension", action="append", metavar="FILE", help="an extension schema (repeatable)")
    tags.set_defaults(func=cmd_tags)

    walk = sub.add_parser("iff", help="the IFF-85 structure of any IFF file, and its first defect (docs/iff.md)")
    walk.add_argument("file", help="an IFF file (FORM, LIST or CAT), or - for standard input")
    walk.add_argument("--json", action="store_true", help="the tree as JSON, with the defect")
    walk.add_argument("--schema", default=str(DEFAULT_SCHEMA),
                      help="names the chunks of its form with their meaning (default: the toolkit's own)")
    walk.add_argument("--extension", action="append", metavar="FILE", help="an extension schema (repeatable)")
    walk.set_defaults(func=cmd_iff)

    sh = sub.add_parser("show", help="a file as people read it: decimals, enum and flag names (docs/show.md)")
    sh.add_argument("file", help="an OB3D file, or - for standard input")
    sh.add_argument("--offsets", action="store_true", help="the byte offset of every chunk, record and tag")
    sh.add_argument("--color", choices=("auto", "always", "never"), default="auto",
                    help="colour names (auto: only on a terminal, and not when NO_COLOR is set)")
    sh.set_defaults(func=cmd_show)

    pv = sub.add_parser("preview", help="a flat-shaded PNG picture of a file's polygons")
    pv.add_argument("file", help="an OB3D (or OBJ) file, or - for standard input")
    pv.add_argument("-o", "--output", required=True, help="the PNG to write, or - for standard output")
    pv.add_argument("--view", choices=("iso", "front", "back", "left", "right", "top", "bottom"), default="iso",
                    help="where the model is seen from (default: iso, from the front right and above)")
    pv.add_argument("--size", type=_picture_size, default=512, help="the picture's width and height in pixels "
                    f"({preview_sizes().start}..{preview_sizes().stop - 1}, default 512)")
    pv.set_defaults(func=cmd_preview)

    inf = sub.add_parser("info", help="one screen about a file: chunks, settings, hierarchy, counts, bounds, validity")
    inf.add_argument("file", help="an OB3D file, or - for standard input")
    inf.set_defaults(func=cmd_info)

    val = sub.add_parser("validate", help="the meaning-level rules (R19, R21, R22, R23, R38) a decodable file breaks")
    val.add_argument("file", help="an OB3D file, or - for standard input")
    val.add_argument("--json", action="store_true", help="the findings as JSON")
    whose = "whose validator: the toolkit's reference (default, which reads the schema), or a codec's"
    val.add_argument("--codec", type=str.lower, choices=("reference", *CODEC_NAMES), default="reference", help=whose)
    val.set_defaults(func=cmd_validate)

    conv = sub.add_parser("convert", help="OBJ and glTF to and from OB3D (docs/convert.md)")
    conv.add_argument("input", help="the model to read (.obj, .gltf, .glb, .ob3d), or - with --from")
    conv.add_argument("output", help="the file to write (.obj, .gltf, .glb, .ob3d), or - with --to")
    conv.add_argument("--from", dest="source", choices=("obj", "gltf", "glb", "ob3d"),
                      help="the input's format, if its name does not say")
    conv.add_argument("--to", choices=("obj", "gltf", "glb", "ob3d"),
                      help="the output's format, if its name does not say")
    conv.add_argument("--float", choices=("double", "single"), default="double",
                      help="coordinates in OB3D as IEEEDOUBLE (every OBJ decimal survives) or IEEESINGLE")
    conv.set_defaults(func=cmd_convert)

    bl = sub.add_parser("blender", help="build the Blender extension: File > Import and > Export (docs/blender.md)")
    bl.add_argument("--out", default=str(BUILD_DIR / "blender"), help="where the zip goes (default: build/blender)")
    bl.set_defaults(func=cmd_blender)

    gen = sub.add_parser("generate", help="regenerate generated/ from the schema")
    gen.add_argument("--check", action="store_true", help="exit 1 listing stale or missing files; write nothing")
    gen.add_argument("--schema", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    gen.add_argument("--out", help="where to write (default: generated/ of the checkout)")
    gen.add_argument("--target", action="append", help="only this target (repeatable)")
    gen.add_argument("--extension", action="append", metavar="FILE",
                     help="an extension schema (repeatable); needs --out; also writes the reference to OUT/docs")
    gen.set_defaults(func=cmd_generate)

    dec = sub.add_parser("decode", help="decode an OB3D file to OB3D-JSON on stdout")
    dec.add_argument("file", help="the OB3D file, or - for standard input")
    dec.add_argument("--lenient", action="store_true", help="keep undecodable chunks verbatim (R17)")
    dec.add_argument("--codec", type=str.lower, default="python", choices=list(CODEC_NAMES),
                     help="the codec (default python)")  # fmt: skip
    dec.add_argument("--stream", action="store_true",
                     help="decode one record at a time, in memory independent of the file's size")
    dec.set_defaults(func=cmd_decode)

    cp = sub.add_parser("copy", help="stream a file through the streaming encoder (byte for byte when valid)")
    cp.add_argument("input", help="the OB3D file, or - for standard input")
    cp.add_argument("output", help="a file, or - (a pipe: sizes are declared, not patched)")
    cp.add_argument("--codec", type=str.lower, default="python", choices=list(CODEC_NAMES),
                     help="the codec (default python)")  # fmt: skip
    cp.set_defaults(func=cmd_copy)

    enc = sub.add_parser("encode", help="encode OB3D-JSON to an OB3D file")
    enc.add_argument("file", help="the OB3D-JSON text, or - for standard input")
    enc.add_argument("-o", "--output", required=True, help="output file, or - for stdout")
    enc.add_argument("--codec", type=str.lower, default="python", choices=list(CODEC_NAMES),
                     help="the codec (default python)")  # fmt: skip
    enc.set_defaults(func=cmd_encode)
    docs = sub.add_parser("docs", help="build the HTML spec reference")
    docs.add_argument("--out", help="where to write the site (default build/docs in a checkout)")
    docs.add_argument("--schema", default=str(DEFAULT_SCHEMA), help="the schema (default: the toolkit's own)")
    docs.add_argument("--extension", action="append", metavar="FILE", help="an extension schema (repeatable)")
    docs.add_argument("--json-keys", metavar="MD", help="instead: rewrite the key tables of this Markdown file")
    docs.add_argument("--messages", metavar="MD", help="instead: write the message catalog to this Markdown file")
    docs.set_defaults(func=cmd_docs)

    bench = sub.add_parser("bench", help="benchmark the codecs side by side (docs/performance.md)")
    bench.add_argument("--codec", action="append", type=str.lower,
                       choices=[*CODEC_NAMES, "python-pure", "oracle", "kaitai", "kaitai-js", "floor"],
                       help="a codec to measure (repeatable; default all but the floor)")
    bench.add_argument("--file", help="measure one codec on this file instead of the workloads")
    bench.add_argument("--op", choices=["decode", "encode", "view", "stream", "restream"], default="decode",
                       help="with --file: what to time (default decode)")
    bench.add_argument("--repeat", type=int, default=5, help="timed runs after a warm-up (default 5)")
    bench.add_argument("--json", action="store_true", help="with --file: the figures as one JSON line")
    bench.add_argument("--sizes", default="10000,100000,1000000", help="mesh workload vertex counts")
    bench.add_argument("--rich", type=int, default=20000, help="records per chunk of the rich workload")
    bench.add_argument("--stream-sizes", default="1000000,10000000",
                       help="mesh vertex counts for streaming decode and restreaming ('' for none)")
    bench.add_argument("--out", default=str(BUILD_DIR / "bench" / "report"), help="where the report goes")
    bench.set_defaults(func=cmd_bench)

    conf = sub.add_parser("conformance", help="run the conformance corpus and properties against an implementation")
    conf.add_argument("--reader", metavar="CMD", help='a reader command, e.g. "my-reader {file}"')
    conf.add_argument("--writer", metavar="CMD", help='a writer command, e.g. "my-writer {json} {out}"')
    conf.add_argument("--testee", metavar="CMD", help="a program speaking the testee protocol on stdin/stdout")
    conf.add_argument("--codec", type=str.lower, choices=[*CODEC_NAMES, "all"], help="our own codecs")
    conf.add_argument("--generated", metavar="DIR",
                      help="the codecs of a tree ob3d generate --out wrote (and ob3d build built), for --schema")
    conf.add_argument("--schema", default=str(DEFAULT_SCHEMA), help="with --generated: the schema DIR was made from")
    conf.add_argument("--failure-list", metavar="FILE", help="tests expected to fail, one name a line")
    conf.add_argument("--update-failure-list", action="store_true",
                      help="rewrite --failure-list FILE with the tests that fail now (its leading comment kept)")
    conf.add_argument("--junit", metavar="FILE", help="write a JUnit XML report")
    conf.add_argument("--deep", action="store_true", help="10,000 examples per property instead of 300")
    conf.add_argument("--examples", type=int, help="examples per property")
    conf.set_defaults(func=cmd_conformance)

    rf = sub.add_parser("refresh", help="after generate and build: rewrite the corpus, the example readers' "
                        "failure lists and the docs' worked examples from what the tools do now")
    rf.set_defaults(func=cmd_refresh)

    bd = sub.add_parser("build", help="build the codecs of a tree ob3d generate --out wrote (the targets that need it)")
    bd.add_argument("dir", help="the tree (one folder per target); programs go to DIR/build/<target>")
    bd.add_argument("--into", metavar="OUT", help="build under OUT/<target> instead (setup.sh: generated/ into build/)")
    bd.add_argument("--sanitized", action="store_true",
                    help="also a copy built with the language's sanitizers, where a target has one (OUT/<target>-asan)")
    bd.add_argument("--skip-missing", action="store_true",
                    help="say and pass over a target whose compiler or tools are not installed, rather than fail")
    bd.add_argument("--test", action="store_true",
                    help="also build and run the tree's own unit tests and examples, warnings as errors")
    bd.add_argument("--no-werror", action="store_true", help="with --test: do not treat warnings as errors")
    bd.add_argument("--target", action="append", choices=buildable(), metavar="NAME",
                    help=f"build only this target (repeatable; one of {', '.join(buildable())})")
    bd.set_defaults(func=cmd_build)

    sw = sub.add_parser("sweep", help="systematic differential sweeps over every codec (docs/fuzzing.md)")
    sw.add_argument("--codec", default="all", help="comma-separated codecs, or all (default)")
    sw.add_argument("--sample", type=int, default=1, help="keep every Nth input of each kind (default: every one)")
    sw.add_argument("--kinds", help="comma-separated: truncate, overwrite, edge, json (default: all)")
    sw.add_argument("--show", type=int, default=10, help="disagreements to print (default 10)")
    sw.add_argument("--tools", action="store_true",
                    help="instead: the converter and the field tools on hostile glTF, OBJ, MTL and OB3D "
                         "(kinds gltf, obj, mtl, ob3d)")  # fmt: skip
    sw.set_defaults(func=cmd_sweep)

    fz = sub.add_parser("fuzz", help="coverage-guided differential fuzzing across codecs (docs/fuzzing.md)")
    fz.add_argument("--codec", default="all", help="comma-separated codecs compared with python, or all (default)")
    fz.add_argument("--seconds", type=int, default=300, help="how long to run (default 300)")
    fz.add_argument("--runs", type=int, default=0, help="stop after this many inputs (default: no limit)")
    fz.add_argument("--work", default=str(BUILD_DIR / "fuzz"), help="corpus and findings directory")
    fz.set_defaults(func=cmd_fuzz)
    return p


def _stdout_failed(exc: OSError) -> int:
    """A write to standard output the system refused: a closed pipe ends quietly, as Unix
    tools do; anything else is the io-error line (docs/cli.md)."""
    import errno

    if exc.errno == errno.EPIPE:
        return 0
    print(CliIoError("-", "write", exc), file=sys.stderr)
    return EXIT_USAGE


def main(argv: Sequence[str] | None = None) -> int:
    try:
        with guarded_stdout():
            return _main(argv)
    except StdoutError as exc:
        return _stdout_failed(exc)


def _main(argv: Sequence[str] | None = None) -> int:
    try:
        args = parser().parse_args(argv)  # --help and --version print, and may meet a full disk
    except SystemExit as done:
        sys.stdout.flush()
        return int(done.code or 0) if not isinstance(done.code, str) else EXIT_USAGE
    try:
        code = int(args.func(args))
        sys.stdout.flush()
        return code
    except CliIoError as exc:
        if exc.path == "-" and isinstance(exc.__context__, StdoutError):
            # main() says it, once: what the failed write left buffered fails again on the way out
            raise exc.__context__ from None
        print(exc, file=sys.stderr)
        return EXIT_USAGE
    except FileNotFoundError as exc:
        # a codec program not built, a schema or template not there: one line, not a traceback
        print(f"ob3d: {f'{exc.strerror}: {exc.filename}' if exc.filename else exc}", file=sys.stderr)
        return EXIT_USAGE
    except StaleBuild as exc:  # a codec program built from another schema
        print(f"ob3d: {exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":
    raise SystemExit(main())
