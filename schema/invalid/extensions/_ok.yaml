# A valid extension the broken ones below are compared with.
extension: {name: GOOD, title: "a test extension", version: "1", doc: "test only", range: {from: 0x000D0000, to: 0x000D00FF}}
tag_bases:
  GOOD_TagBase: {value: 0x000D0000, doc: "test"}
tags:
  GOOD_One: {base: GOOD_TagBase, offset: 0, value: 0x000D0000, doc: "one", fields: [{name: n, type: ULONG}]}
