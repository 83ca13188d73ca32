# wfsimaabilit1: 0.5:
  , _list:
  []
