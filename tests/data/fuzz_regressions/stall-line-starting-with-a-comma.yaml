,ormat: 1
name: x
