# expect: schema/invalid/extensions/overlaps-another.yaml:3:82: /extension/range: range 0x000d0080..0x000d0fff overlaps extension GOOD (schema/invalid/extensions/_ok.yaml) [extensions]
# Loaded after _ok.yaml: claims part of GOOD's range.
extension: {name: CLASH, title: "broken", version: "1", doc: "test only", range: {from: 0x000D0080, to: 0x000D0FFF}}
tags:
  CLASH_One: {base: OB3D_TagBase, offset: 0, value: 0x000D0090, doc: "one", fields: []}
