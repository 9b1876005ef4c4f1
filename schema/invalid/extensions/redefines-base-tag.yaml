# expect: schema/invalid/extensions/redefines-base-tag.yaml:8:18: /tags/VERT_Position: tag VERT_Position is already defined by the base schema or another extension [extensions]
# An extension may not replace a tag of the base schema.
extension: {name: BAD, title: "broken", version: "1", doc: "test only", range: {from: 0x000E0000, to: 0x000E00FF}}
tag_bases:
  BAD_TagBase: {value: 0x000E0000, doc: "test"}
tags:
  BAD_One: {base: BAD_TagBase, offset: 0, value: 0x000E0000, doc: "one", fields: []}
  VERT_Position: {base: BAD_TagBase, offset: 1, value: 0x000E0001, doc: "again", fields: []}
