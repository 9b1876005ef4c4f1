# expect: schema/invalid/extensions/range-outside-reserved.yaml:3:80: /extension/range: range 0x00010000..0x000100ff is not inside a reserved range of the base schema (R17) [extensions]
# An extension that claims tag values of the base schema's own VERT range.
extension: {name: BAD, title: "broken", version: "1", doc: "test only", range: {from: 0x00010000, to: 0x000100FF}}
tag_bases:
  BAD_TagBase: {value: 0x00010000, doc: "test"}
tags:
  BAD_One: {base: BAD_TagBase, offset: 9, value: 0x00010009, doc: "one", fields: []}
