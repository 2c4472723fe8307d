# Input of docs.param_gen_refuses_a_view_of_an_unknown_field: the view's `from: gains` names no
# field of the struct it is cut from, which tacsim_param_gen refuses (file:line and the name).
namespace: fixture
doc: "a view with a typo in a source field"
structs:
  - name: LoopParams
    fields:
      - key: gain
        type: double
        default: 1.0
        doc: "loop gain [1]"
views:
  - name: ControllerParams
    of: LoopParams
    fields:
      - key: k
        from: gains
