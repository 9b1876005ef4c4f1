# expect: schema/invalid/extensions/value-outside-own-range.yaml:7:50: /tags/BAD_Far/value: value 0x000e1000 lies outside extension BAD's range 0x000e0000..0x000e00ff [tag-values]
extension: {name: BAD, title: "broken", version: "1", doc: "test only", range: {from: 0x000E0000, to: 0x000E00FF}}
tag_bases:
  BAD_TagBase: {value: 0x000E0000, doc: "test"}
  BAD_FarBase: {value: 0x000E1000, doc: "test"}
tags:
  BAD_Far: {base: BAD_FarBase, offset: 0, value: 0x000E1000, doc: "beyond its range", fields: []}
