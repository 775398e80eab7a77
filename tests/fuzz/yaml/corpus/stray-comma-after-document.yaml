  "OR@*": {abs: 0}
,  "progress@*": {abs: 2.0}
