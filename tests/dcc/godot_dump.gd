extends SceneTree
# Loads each imported scene named on the command line (after --) and prints JSON: meshes with their
# blend shapes, skeletons with their bones, animations with their tracks and lengths.
func walk(node, out):
    if node is MeshInstance and node.mesh:
        var shapes = []
        for i in range(node.mesh.get_blend_shape_count()):
            shapes.append(node.mesh.get_blend_shape_name(i))
        out["meshes"].append({"name": node.name, "shapes": shapes, "surfaces": node.mesh.get_surface_count(), "skinned": node.skeleton != NodePath("")})
    if node is Skeleton:
        var bones = []
        for i in range(node.get_bone_count()):
            bones.append(node.get_bone_name(i))
        out["skeletons"].append(bones)
    if node is AnimationPlayer:
        for a in node.get_animation_list():
            var anim = node.get_animation(a)
            out["animations"].append({"name": a, "length": anim.length, "tracks": anim.get_track_count()})
    for c in node.get_children():
        walk(c, out)

# A state of the scene: every mesh's blend shape weights and every bone's pose, as numbers.
func state(node, values):
    if node is MeshInstance and node.mesh:
        for i in range(node.mesh.get_blend_shape_count()):
            values.append(node.get("blend_shapes/" + node.mesh.get_blend_shape_name(i)))
    if node is Skeleton:
        for i in range(node.get_bone_count()):
            var t = node.get_bone_pose(i)
            values.append(t.origin.x + t.origin.y + t.origin.z + t.basis.x.x + t.basis.y.y + t.basis.z.z + t.basis.x.y)
    for c in node.get_children():
        state(c, values)

func find_player(node):
    if node is AnimationPlayer:
        return node
    for c in node.get_children():
        var p = find_player(c)
        if p:
            return p
    return null

# Plays each clip: the largest change of any shape weight or bone pose between its start and its keys.
func play(root, out):
    var player = find_player(root)
    if player == null:
        return
    for a in out["animations"]:
        player.play(a["name"])
        player.seek(0.0, true)
        var first = []
        state(root, first)
        var moved = 0.0
        # At every key of the clip (at most 100 of them, spread over it).
        var anim = player.get_animation(a["name"])
        var times = []
        for t in range(anim.get_track_count()):
            for k in range(anim.track_get_key_count(t)):
                times.append(anim.track_get_key_time(t, k))
        times.sort()
        var step = max(1, times.size() / 100)
        for k in range(0, times.size(), step):
            player.seek(times[k], true)
            var now = []
            state(root, now)
            for i in range(min(first.size(), now.size())):
                moved = max(moved, abs(now[i] - first[i]))
        a["moved"] = moved
        player.stop()

func _init():
    var args = OS.get_cmdline_args()
    var files = []
    var after = false
    for a in args:
        if after:
            files.append(a)
        if a == "--":
            after = true
    var result = {}
    for f in files:
        var packed = load("res://" + f)
        var out = {"meshes": [], "skeletons": [], "animations": []}
        if packed == null:
            out["error"] = "not imported"
        else:
            var root = packed.instance()
            get_root().add_child(root)
            walk(root, out)
            play(root, out)
            root.queue_free()
        result[f] = out
    print("MIEN_JSON " + to_json(result))
    quit()
