<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="zh_CN">
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cpp" line="137" />
        <source>Facial rigging and expression retargeting workstation</source>
        <translation>面部绑定与表情重定向工作站</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="140" />
        <source>Mesh or scene file to open</source>
        <translation>要打开的网格或场景文件</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="39" />
        <source>Open the built-in sample head</source>
        <translation>打开内置示例头部</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="41" />
        <source>Save a picture of the window once the scene is shown, then quit</source>
        <translation>场景显示后保存窗口截图，然后退出</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="45" />
        <source>With --screenshot: the 3D view's own picture, without the rest of the window</source>
        <translation>与 --screenshot 一起使用：只保存 3D 视图本身的画面，不含窗口其余部分</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="47" />
        <source>Show the scene's first clip at this time, in seconds, paused</source>
        <translation>暂停显示场景第一个剪辑在此时刻（秒）的画面</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="49" />
        <source>Start with the wireframe overlay</source>
        <translation>启动时显示线框叠加</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="52" />
        <source>Bring this panel to the front (landmarks, fit, transfer, bones, detail, tears, expressions)</source>
        <translation>将此面板置于前面（landmarks、fit、transfer、bones、detail、tears、expressions）</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="57" />
        <source>Fit, transfer every expression and preview this one on the template and the result</source>
        <translation>拟合、迁移全部表情，并在模板和结果上预览此表情</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="60" />
        <source>Start with the Place Landmarks tool</source>
        <translation>启动时使用放置特征点工具</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="62" />
        <source>Frame each view on its mesh's landmarks</source>
        <translation>将每个视图对准其网格的特征点</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="65" />
        <source>Draw N orbiting frames at rest and N while navigating, print both mean frame times, then quit</source>
        <translation>静止时和导航时各绘制 N 帧环绕画面，输出两者的平均帧时间，然后退出</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="68" />
        <source>Mesh, scene or project file to open</source>
        <translation>要打开的网格、场景或项目文件</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="70" />
        <source>Window size, e.g. 1600x1000</source>
        <translation>窗口大小，例如 1600x1000</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="72" />
        <source>Start from the front, side or top view</source>
        <translation>从正视、侧视或顶视开始</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="75" />
        <source>Rig the head automatically and show the rig</source>
        <translation>自动绑定头部并显示绑定</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="77" />
        <source>With --auto-rig: select this joint and the Pose Bones tool</source>
        <translation>配合 --auto-rig：选中此关节并启用“摆放骨骼”工具</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="80" />
        <source>Load detail regions (JSON) onto the head and show them</source>
        <translation>将细节区域（JSON）加载到头部并显示</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="83" />
        <source>With --detail: the time of the clip to show, in seconds</source>
        <translation>配合 --detail：要显示的片段时间（秒）</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="86" />
        <source>With --detail: show the first region's pattern layer gizmo</source>
        <translation>与 --detail 一起：显示第一个区域的图案图层控件</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="89" />
        <source>Add a shedding tear and a drop at the head's left eye and show them, framed</source>
        <translation>在头部左眼添加一条流淌的泪水和一滴泪滴并居中显示</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="91" />
        <source>Load tears (JSON) onto the head and show them, framed</source>
        <translation>将泪水（JSON）加载到头部并居中显示</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="94" />
        <source>With --tears: the time of the clip to show, in seconds</source>
        <translation>与 --tears 一起：要显示的片段时间（秒）</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="97" />
        <source>Show the Expressions panel with the head's shapes</source>
        <translation>显示带有头部形状的表情面板</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="99" />
        <source>Drive the head's shapes with a captured take (CSV) and show it</source>
        <translation>用捕捉的表演（CSV）驱动头部的形状并显示</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="102" />
        <source>With --take: the time of the take to show, in seconds</source>
        <translation>与 --take 一起使用：要显示的表演时间（秒）</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="106" />
        <source>Save the project to this file once the scene is shown (rigged with --auto-rig), then quit</source>
        <translation>场景显示后（使用 --auto-rig 时绑定后）将项目保存到此文件，然后退出</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="111" />
        <source>Export the template to this file once the scene is shown (and saved with --save-as), then quit</source>
        <translation>场景显示后（使用 --save-as 时保存后）将模板导出到此文件，然后退出</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="512" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cpp" line="513" />
        <source>Mien did not close cleanly last time. Restore the unsaved work?</source>
        <translation>Mien 上次未正常关闭。是否恢复未保存的工作？</translation>
    </message>
</context>
<context>
    <name>mien::widgets::BonesDock</name>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="86" />
        <source>Bones</source>
        <translation>骨骼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="135" />
        <source>Facial bones: k-means groups on the facial mask (seed §4.3.2); releasing the slider re-rigs</source>
        <translation>面部骨骼：面部遮罩上的 k 均值分组（原文 §4.3.2）；松开滑块即重新绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="140" />
        <source>Facial bones</source>
        <translation>面部骨骼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="153" />
        <source>Depth groups of the head (seed: 3): the front one is the facial mask, the back one the back of the head</source>
        <translation>头部的深度分组（原文：3）：最前一组为面部遮罩，最后一组为后脑</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="154" />
        <source>Head groups</source>
        <translation>头部分组</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="155" />
        <source>How much denser the bones are around the eyes (1: like the rest of the face)</source>
        <translation>眼部周围骨骼的加密倍数（1：与面部其他部分相同）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="156" />
        <source>How much denser the bones are around the mouth (1: like the rest of the face)</source>
        <translation>嘴部周围骨骼的加密倍数（1：与面部其他部分相同）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="157" />
        <source>Eye density</source>
        <translation>眼部密度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="158" />
        <source>Mouth density</source>
        <translation>嘴部密度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="160" />
        <source>Smooth (bone heat)</source>
        <translation>平滑（骨骼热扩散）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="160" />
        <source>Rigid (seed)</source>
        <translation>刚性（原文）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="162" />
        <source>Smooth: bone heat, at most 4 influences. Rigid: each vertex follows one bone, as the seed groups them</source>
        <translation>平滑：骨骼热扩散，最多 4 个影响。刚性：每个顶点跟随一根骨骼，按原文分组</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="163" />
        <source>Weights</source>
        <translation>权重</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="165" />
        <source>Linear blend</source>
        <translation>线性混合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="165" />
        <source>Dual quaternion</source>
        <translation>对偶四元数</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="166" />
        <source>How the preview deforms the mesh; dual quaternions keep volume under twist</source>
        <translation>预览如何变形网格；对偶四元数在扭转时保持体积</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="167" />
        <source>Skinning</source>
        <translation>蒙皮</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="539" />
        <source>%1 facial bones (preview, %2 ms)</source>
        <translation>%1 根面部骨骼（预览，%2 毫秒）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="99" />
        <source>Auto-Rig</source>
        <translation>自动绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="101" />
        <source>Place head, neck, jaw, eye and facial bones on the mesh of the template view and weight it (Ctrl+Shift+R)</source>
        <translation>在模板视图的网格上放置头、颈、下颌、眼和面部骨骼并计算权重（Ctrl+Shift+R）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="102" />
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="104" />
        <source>Show the rig in the template view</source>
        <translation>在模板视图中显示绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="110" />
        <source>Joint</source>
        <translation>关节</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="110" />
        <source>Vertices</source>
        <translation>顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="112" />
        <source>The joint hierarchy; select a joint to see its weights and pose it</source>
        <translation>关节层级；选择一个关节以查看其权重并摆姿势</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="168" />
        <source>Fit bone poses to the blend shapes</source>
        <translation>将骨骼姿势拟合到混合形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="170" />
        <source>Also fit a bone pose to each blend shape of the head (how much of each shape the bones reproduce) and play them in turn as the clip "shapes"; a head without blend shapes rigs without it</source>
        <translation>同时为头部的每个混合形状拟合一个骨骼姿势（骨骼能重现每个形状的多少），并以剪辑“shapes”依次播放；没有混合形状的头部不做此步绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn X</source>
        <translation>绕 X 旋转</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn Y</source>
        <translation>绕 Y 旋转</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="178" />
        <source>Turn Z</source>
        <translation>绕 Z 旋转</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="182" />
        <source>Turn the selected joint about the scene's axis, in degrees (preview only)</source>
        <translation>绕场景坐标轴旋转所选关节，单位为度（仅预览）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="193" />
        <source>Save Pose as Shape</source>
        <translation>将姿势保存为形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="195" />
        <source>Keep the pose of the turn sliders as a blend shape of the rig (for the Expressions panel and export)</source>
        <translation>将旋转滑块的姿势保存为绑定的混合形状（用于表情面板和导出）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="117" />
        <source>The rig's clips: chew (seed Fig. 4.11-4.12), blink (Fig. 4.13), head turn (Fig. 4.8)</source>
        <translation>绑定的动画片段：咀嚼（原文图 4.11-4.12）、眨眼（图 4.13）、转头（图 4.8）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="118" />
        <source>Play Clip</source>
        <translation>播放片段</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="120" />
        <source>Play the clip in the timeline (it loops; the timeline scrubs it)</source>
        <translation>在时间轴中播放片段（循环；可用时间轴拖动）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="538" />
        <source>%1 facial bones (preview, %2 ms): release the slider to rig</source>
        <translation>%1 根面部骨骼（预览，%2 毫秒）：松开滑块以绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="576" />
        <source>Select a joint and turn it first: the pose becomes the shape</source>
        <translation>请先选择并旋转一个关节：该姿势将成为形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="583" />
        <source>The rig has no skinned mesh</source>
        <translation>绑定没有蒙皮网格</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="597" />
        <source>Save pose as shape %1</source>
        <translation>将姿势保存为形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="598" />
        <source>Saved the pose as the rig's shape %1</source>
        <translation>已将姿势保存为绑定的形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="612" />
        <source>Rig clip %1</source>
        <translation>绑定片段 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="282" />
        <source>Open or import a head first</source>
        <translation>请先打开或导入头部模型</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="301" />
        <source>Rigging</source>
        <translation>正在绑定</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="312" />
        <source>; bones fitted to %1 shapes, RMS error %2 % of the shape's motion on average, %3 % at most</source>
        <translation>；骨骼已拟合到 %1 个形状，RMS 误差平均为形状运动的 %2 %，最多 %3 %</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="326" />
        <source>Rigged: %1 joints</source>
        <translation>已绑定：%1 个关节</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="332" />
        <source>Auto-rig: %1 joints, %2 facial bones</source>
        <translation>自动绑定：%1 个关节，%2 根面部骨骼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="344" />
        <source>No rig yet: Auto-Rig places the bones on the mesh of the template view</source>
        <translation>尚无绑定：自动绑定会在模板视图的网格上放置骨骼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="384" />
        <source>Rig: %1 joints (%2 facial), %3 clips</source>
        <translation>绑定：%1 个关节（%2 个面部），%3 个片段</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="387" />
        <source>Note: %1</source>
        <translation>注意：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="417" />
        <source>weight of %1</source>
        <translation>%1 的权重</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="470" />
        <source>Cannot place %1 facial bones: the facial mask has %2 vertices</source>
        <translation>无法放置 %1 根面部骨骼：面部遮罩只有 %2 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="513" />
        <source>Cannot place %1 facial bones: %2</source>
        <translation>无法放置 %1 根面部骨骼：%2</translation>
    </message>
</context>
<context>
    <name>mien::widgets::BrushSelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="59" />
        <location filename="../widgets/viewport/selection_tools.cpp" line="152" />
        <source>Brush select</source>
        <translation>笔刷选择</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="62" />
        <source>Drag to paint vertices into the selection, Ctrl+drag erases; [ and ] resize the brush (%1 px)</source>
        <translation>拖动将顶点涂入选区，Ctrl+拖动擦除；[ 和 ] 调整笔刷大小（%1 像素）</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="152" />
        <source>Brush deselect</source>
        <translation>笔刷取消选择</translation>
    </message>
</context>
<context>
    <name>mien::widgets::CorrespondenceDock</name>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="118" />
        <source>Closest point</source>
        <translation>最近表面点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Thin-plate</source>
        <translation>薄板样条</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Shepard</source>
        <translation>Shepard</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="121" />
        <source>How landmark motion spreads to the other vertices: the best affine motion plus the inverse-distance blend of the rest (default: keeps the lids' edges where they belong), a thin-plate spline, or the inverse-distance blend alone</source>
        <translation>地标运动如何扩散到其他顶点：最佳仿射运动加上其余部分的反距离混合（默认：让眼睑边缘保持在原位）、薄板样条，或仅反距离混合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>Eigen (fast)</source>
        <translation>Eigen（快速）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>Ceres (barrier)</source>
        <translation>Ceres（屏障）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="125" />
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="126" />
        <source>Remove fold-overs while keeping the template's shape; Ceres adds a barrier against inverted triangles</source>
        <translation>在保持模板形状的同时消除折叠；Ceres 额外加入防止三角形翻转的屏障</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="127" />
        <source>Map</source>
        <translation>映射</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="128" />
        <source>Field</source>
        <translation>位移场</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="129" />
        <source>Refine</source>
        <translation>优化</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="112" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="131" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="237" />
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="118" />
        <source>Nearest vertex</source>
        <translation>最近顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="119" />
        <source>Closest point on the target surface, or the nearest target vertex (the seed's mapping)</source>
        <translation>目标表面上的最近点，或最近的目标顶点（原论文的映射）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="132" />
        <source>Fit the template to the target: align, displacement field, map, order check, refine (Ctrl+Shift+F)</source>
        <translation>将模板拟合到目标：对齐、位移场、映射、顺序检查、优化（Ctrl+Shift+F）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="133" />
        <source>Ctrl+Shift+F</source>
        <translation>Ctrl+Shift+F</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="138" />
        <source>Show the fitted template in the target view</source>
        <translation>在目标视图中显示拟合后的模板</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="145" />
        <source>Colour the template by the fitted part</source>
        <translation>按拟合部分为模板着色</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="147" />
        <source>1 where the template is fitted to the target, 0 where it follows (mouth and eye sockets, separate parts)</source>
        <translation>1 表示模板拟合到目标的部分，0 表示跟随的部分（口腔、眼窝、独立部件）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="150" />
        <source>Exclude Selection</source>
        <translation>排除所选</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="151" />
        <source>Leave the vertices selected on the template (brush: B) out of the fit</source>
        <translation>将模板上所选的顶点（笔刷：B）排除在拟合之外</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="152" />
        <source>Include Selection</source>
        <translation>包含所选</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="153" />
        <source>Fit the vertices selected on the template even where the automatic mask left them out</source>
        <translation>即使自动遮罩排除了，也拟合模板上所选的顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="154" />
        <source>Clear Edits</source>
        <translation>清除修改</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="155" />
        <source>Back to the automatic mask</source>
        <translation>恢复自动遮罩</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="161" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="164" />
        <source>Select template vertices first (brush select, B, in the template view)</source>
        <translation>请先选择模板顶点（在模板视图中使用笔刷选择，B）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="169" />
        <source>Fix by hand: tool C, drag in the target view</source>
        <translation>手动修正：工具 C，在目标视图中拖动</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="171" />
        <source>Clear Pins</source>
        <translation>清除图钉</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="172" />
        <source>Remove every manual fix and re-fit</source>
        <translation>移除所有手动修正并重新拟合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="180" />
        <source>Fold-overs left (click to frame):</source>
        <translation>剩余折叠（点击可框选）：</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="225" />
        <source>Exclude %1 vertices from the fit</source>
        <translation>从拟合中排除 %1 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="225" />
        <source>Include %1 vertices in the fit</source>
        <translation>将 %1 个顶点纳入拟合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="234" />
        <source>Clear the fit mask edits</source>
        <translation>清除拟合遮罩的修改</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="243" />
        <source>Pin vertex %1</source>
        <translation>固定顶点 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="249" />
        <source>Remove the pin of vertex %1</source>
        <translation>移除顶点 %1 的图钉</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="254" />
        <source>Clear the pins</source>
        <translation>清除图钉</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="262" />
        <source>Import a template and a target first</source>
        <translation>请先导入模板和目标</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="289" />
        <source>Fitting</source>
        <translation>正在拟合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="316" />
        <source>Fitted: %1 fold-overs before the refine, %2 after</source>
        <translation>拟合完成：优化前 %1 处折叠，优化后 %2 处</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="335" />
        <source>Not fitted yet. Place landmarks on both meshes (at least four named alike), then Fit.</source>
        <translation>尚未拟合。请在两个网格上放置特征点（至少四个同名），然后拟合。</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="413" />
        <source>Warning: the landmarks fit only mirrored (%1 % apart mirrored, %2 % as they are): one head is mirrored, or its left and right landmarks are swapped</source>
        <translation>警告：特征点只有镜像后才吻合（镜像后相距 %1 %，原样相距 %2 %）：某个头部被镜像了，或其左右特征点对调了</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="418" />
        <source>Warning: the landmarks are %1 % of the target's size apart after alignment: some are misplaced or name other points on the two heads</source>
        <translation>警告：对齐后特征点相距目标尺寸的 %1 %：有些特征点放错了，或在两个头部上指的是不同的点</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="425" />
        <source>
Field: thin-plate (the field chosen left %n fold-overs)</source>
        <translation><numerusform>
场：薄板样条（所选的场留下了 %n 处翻折）</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="429" />
        <source>
Mask edits: %1 vertices excluded, %2 included</source>
        <translation>
遮罩修改：排除 %1 个顶点，包含 %2 个</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="67" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="347" />
        <source>fitted part</source>
        <translation>拟合部分</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="63" />
        <source>alignment</source>
        <translation>对齐</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="65" />
        <source>displacement field</source>
        <translation>位移场</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="69" />
        <source>mapping</source>
        <translation>映射</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="71" />
        <source>refine</source>
        <translation>优化</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="75" />
        <source>no</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="80" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="91" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="99" />
        <source>Elsewhere</source>
        <translation>其他位置</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="97" />
        <source>Jaw line</source>
        <translation>下颌线</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="96" />
        <source>Brows</source>
        <translation>眉毛</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="95" />
        <source>Nose</source>
        <translation>鼻子</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="93" />
        <source>Right eye</source>
        <translation>右眼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="93" />
        <source>Left eye</source>
        <translation>左眼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="94" />
        <source>Mouth</source>
        <translation>嘴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="98" />
        <source>Ears</source>
        <translation>耳朵</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="120" />
        <source>Affine + Shepard</source>
        <translation>仿射 + Shepard</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="139" />
        <source>Colour by the distance (mm)</source>
        <translation>按距离着色（毫米）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="141" />
        <source>Colour the target view by the distance between the target and the fitted template, in millimetres, over the part the fit covers; the ramp ends at the 99th percentile</source>
        <translation>按目标与拟合模板之间的距离（毫米）为目标视图着色，仅限拟合覆盖的部分；色阶止于第 99 百分位</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="396" />
        <source>%1 landmark pairs, %2 mm apart (RMS) after alignment
%3 of %4 template vertices fitted, %5 carried rigidly
fold-overs: %6 before the refine, %7 after (%8)
distance to the target: mean %9 mm, max %10 mm (%11 % and %12 % of its size)
%13 s</source>
        <translation>%1 对特征点，对齐后相距 %2 毫米（RMS）
已拟合 %3/%4 个模板顶点，%5 个部件刚性跟随
折叠：优化前 %6 处，优化后 %7 处（%8）
到目标的距离：平均 %9 毫米，最大 %10 毫米（其尺寸的 %11 % 和 %12 %）
%13 秒</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="422" />
        <source> (re-fit from the %1 stage, the earlier ones reused)</source>
        <translation>（从%1阶段重新拟合，复用之前的阶段）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="424" />
        <source> (nothing changed: the previous fit reused)</source>
        <translation>（没有变化：沿用上次拟合）</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="426" />
        <source>
%n pinned vertices (Fix Correspondence tool, C)</source>
        <translation><numerusform>
%n 个固定顶点（修正对应关系工具，C）</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="427" />
        <source>
Stale: a mesh, a landmark, the mask or a pin changed since. Fit again.</source>
        <translation>
已过期：此后网格、特征点、遮罩或图钉有改动。请重新拟合。</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/transfer_docks.cpp" line="441" />
        <source>%1: %n fold-over(s)</source>
        <translation><numerusform>%1：%n 处折叠</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="447" />
        <source>vertex %1</source>
        <translation>顶点 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="383" />
        <source>fitted template: distance to the target</source>
        <translation>拟合模板：到目标的距离</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="383" />
        <source>target: distance to the fit</source>
        <translation>目标：到拟合的距离</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="384" />
        <source>mm</source>
        <translation>毫米</translation>
    </message>
</context>
<context>
    <name>mien::widgets::DendrogramView</name>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="48" />
        <source>Depth grouping of the head (seed §4.3.1): the height of each merge, by the groups it leaves; click a bar to choose the group count</source>
        <translation>头部的深度分组（原文 §4.3.1）：每次合并的高度，按合并后剩余的组数排列；点击柱形选择组数</translation>
    </message>
    <message>
        <location filename="../widgets/docks/bones_dock.cpp" line="63" />
        <source>dendrogram after Auto-Rig</source>
        <translation>自动绑定后显示树状图</translation>
    </message>
</context>
<context>
    <name>mien::widgets::DetailDock</name>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="48" />
        <location filename="../widgets/docks/detail_dock.cpp" line="382" />
        <location filename="../widgets/docks/detail_dock.cpp" line="631" />
        <source>Detail</source>
        <translation>细节</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="75" />
        <source>Regions of the template view's mesh, each with its pattern layer</source>
        <translation>模板视图网格上的区域，每个区域带有其图案层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="78" />
        <source>Add From Selection</source>
        <translation>从选择添加</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="79" />
        <source>A region of the selected vertices (select them with the vertex or brush tools)</source>
        <translation>由所选顶点组成的区域（用顶点或画笔工具选择）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="80" />
        <source>Grow</source>
        <translation>扩大</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="81" />
        <source>Add a ring of neighbours to the region</source>
        <translation>为区域添加一圈相邻顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="82" />
        <source>Shrink</source>
        <translation>缩小</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="83" />
        <source>Take the border ring off the region</source>
        <translation>去掉区域的边界一圈</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="84" />
        <source>Mirror</source>
        <translation>镜像</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="85" />
        <source>Add the region reflected across the middle of the mesh (left to right)</source>
        <translation>添加沿网格中线镜像的区域（从左到右）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="86" />
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="87" />
        <source>Remove the region</source>
        <translation>移除该区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="103" />
        <source>The region's patterns, summed (P = p1 + p2 + ...); untick one to leave it out</source>
        <translation>区域的图案，相加（P = p1 + p2 + ...）；取消勾选即可略去</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="106" />
        <source>Add Pattern</source>
        <translation>添加图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="107" />
        <source>Add a pattern to the region</source>
        <translation>为区域添加图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="108" />
        <source>Remove Pattern</source>
        <translation>移除图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="109" />
        <source>Remove the selected pattern from the region</source>
        <translation>从区域中移除所选图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="111" />
        <source>Move the selected pattern up the list</source>
        <translation>将所选图案在列表中上移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="113" />
        <source>Move the selected pattern down the list</source>
        <translation>将所选图案在列表中下移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Forehead wrinkles</source>
        <translation>额头皱纹</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Eye-corner wrinkles</source>
        <translation>眼角皱纹</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Cheek wrinkles</source>
        <translation>脸颊皱纹</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Frown</source>
        <translation>皱眉</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="127" />
        <source>Dimple</source>
        <translation>酒窝</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="128" />
        <source>Eye pouch</source>
        <translation>眼袋</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="128" />
        <location filename="../widgets/docks/detail_dock.cpp" line="134" />
        <source>Formula</source>
        <translation>公式</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="129" />
        <source>The seed's pattern functions (section 2.3.1), or your own formula</source>
        <translation>论文中的图案函数（第 2.3.1 节），或您自己的公式</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="130" />
        <source>Pattern</source>
        <translation>图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="133" />
        <source>A formula in x, y, t, alpha, beta, gamma (muparser syntax); Enter applies it</source>
        <translation>关于 x、y、t、alpha、beta、gamma 的公式（muparser 语法）；按回车应用</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="138" />
        <source>How many of the function's units span the region</source>
        <translation>区域跨越函数的多少个单位</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="139" />
        <source>Peak offset in thousandths of the mesh's size; negative sinks</source>
        <translation>最大偏移，以网格尺寸的千分之一计；负值为下陷</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="143" />
        <source>Extent</source>
        <translation>范围</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="144" />
        <source>Amplitude (‰)</source>
        <translation>幅度（‰）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="110" />
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Up</source>
        <translation>向上</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="112" />
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Down</source>
        <translation>向下</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="140" />
        <source>Shape α</source>
        <translation>形状 α</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="141" />
        <source>Shape β</source>
        <translation>形状 β</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="142" />
        <source>Shape γ</source>
        <translation>形状 γ</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Left</source>
        <translation>向左</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>Right</source>
        <translation>向右</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="146" />
        <source>From the centre</source>
        <translation>从中心向外</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="147" />
        <source>How the pattern appears as the expression grows, and is erased in reverse (seed Fig. 2.3)</source>
        <translation>表情增强时图案如何出现，并反向消除（论文图 2.3）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="148" />
        <source>Motion</source>
        <translation>运动</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="149" />
        <source>Share of the region's vertices that move in each period (seed section 2.3.2)</source>
        <translation>每个周期中区域内移动的顶点比例（论文第 2.3.2 节）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="150" />
        <source>Valid vertices (%)</source>
        <translation>有效顶点（%）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="151" />
        <source>Turns the pattern layer about the region's normal, in degrees</source>
        <translation>绕区域法线旋转图案层（度）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="152" />
        <source>Moves the pattern layer across the region</source>
        <translation>在区域内横向移动图案层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="153" />
        <source>Moves the pattern layer up or down the region</source>
        <translation>在区域内上下移动图案层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="154" />
        <source>Scales the pattern layer about its centre (1: fitted to the region)</source>
        <translation>以中心缩放图案图层（1：适配区域）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="156" />
        <source>How far in from the border the patterns fade in, as a share of the region's depth</source>
        <translation>图案从边界向内淡入的距离，占区域深度的比例</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="157" />
        <source>Layer rotation</source>
        <translation>图层旋转</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="158" />
        <source>Layer offset X</source>
        <translation>图层偏移 X</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="159" />
        <source>Layer offset Y</source>
        <translation>图层偏移 Y</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="172" />
        <source>Local subdivision of the regions when baking (each level about 4 times the faces)</source>
        <translation>烘焙时对区域进行局部细分（每级约为 4 倍面数）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="175" />
        <source>What drives the intensity: a ramp up and down, a blend shape's weight or a joint's turn in the head's first clip</source>
        <translation>驱动强度的方式：上升再下降的斜坡、混合形状的权重，或头部第一个片段中关节的旋转</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="176" />
        <source>Driven by</source>
        <translation>驱动方式</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="177" />
        <source>Subdivision</source>
        <translation>细分</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="183" />
        <source>Bake</source>
        <translation>烘焙</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="274" />
        <source>how sharp the folds stand</source>
        <translation>皱褶的尖锐程度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="275" />
        <source>how many folds cross the brow</source>
        <translation>横过额头的皱褶数量</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="279" />
        <location filename="../widgets/docks/detail_dock.cpp" line="285" />
        <location filename="../widgets/docks/detail_dock.cpp" line="290" />
        <source>a multiplier (one knob with the amplitude)</source>
        <translation>乘数（与振幅一起调节）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="280" />
        <source>how fast a line fades beside it (negative: a ridge)</source>
        <translation>线条两侧衰减的快慢（负值：脊）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="281" />
        <source>how many lines fan out</source>
        <translation>呈扇形展开的线条数量</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="286" />
        <source>how close the rings are</source>
        <translation>环之间的疏密</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="291" />
        <source>how wide the cross of the frown is at rest</source>
        <translation>静止时皱眉交叉的宽度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="298" />
        <source>how fast the bumps move across</source>
        <translation>凸起横向移动的快慢</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="299" />
        <source>how fast the bumps move up</source>
        <translation>凸起向上移动的快慢</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="300" />
        <source>how sharp the bumps are</source>
        <translation>凸起的尖锐程度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="303" />
        <source>your formula</source>
        <translation>你的公式</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="304" />
        <source>the formula's own parameter</source>
        <translation>公式自身的参数</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="308" />
        <source>%1 does not appear in %2</source>
        <translation>%1 不出现在 %2 中</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="308" />
        <source>%1: %2, in %3</source>
        <translation>%1：%2，见 %3</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="343" />
        <source>Select at least 3 vertices of the template view's head first (Select Vertices or Brush Select)</source>
        <translation>请先在模板视图的头部选择至少 3 个顶点（选择顶点或画笔选择）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="357" />
        <source>Add detail region</source>
        <translation>添加细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="365" />
        <source>Open a head first</source>
        <translation>请先打开头部模型</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="373" />
        <source>Load detail regions</source>
        <translation>加载细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="399" />
        <source>Grow detail region</source>
        <translation>扩大细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="399" />
        <source>Shrink detail region</source>
        <translation>缩小细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="420" />
        <source>Mirror detail region</source>
        <translation>镜像细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="429" />
        <source>Remove detail region</source>
        <translation>移除细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="467" />
        <source>Add detail pattern</source>
        <translation>添加细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="479" />
        <source>A region keeps at least one pattern: untick it to leave it out, or remove the region</source>
        <translation>区域至少保留一个图案：取消勾选以略去，或移除该区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="483" />
        <source>Remove detail pattern</source>
        <translation>移除细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="496" />
        <source>Reorder detail patterns</source>
        <translation>重新排序细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="508" />
        <source>Enable detail pattern</source>
        <translation>启用细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="508" />
        <source>Disable detail pattern</source>
        <translation>停用细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="575" />
        <source>Not applied: %1</source>
        <translation>未应用：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="578" />
        <source>Edit detail pattern</source>
        <translation>编辑细节图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="593" />
        <source>%1: %2, %3 vertices</source>
        <translation>%1：%2，%3 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="595" />
        <source>no pattern on</source>
        <translation>无启用的图案</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="608" />
        <source>Ramp (up, hold, down)</source>
        <translation>斜坡（上升、保持、下降）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="611" />
        <source>Blend shape %1</source>
        <translation>混合形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="613" />
        <source>Joint %1</source>
        <translation>关节 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="620" />
        <source>The saved regions do not fit the template view's mesh</source>
        <translation>已保存的区域与模板视图的网格不匹配</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="621" />
        <source>No regions: select vertices, then Add From Selection</source>
        <translation>没有区域：先选择顶点，再点击“从选择添加”</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="630" />
        <source>%1 regions</source>
        <translation>%1 个区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="463" />
        <location filename="../widgets/docks/detail_dock.cpp" line="745" />
        <location filename="../widgets/docks/detail_dock.cpp" line="787" />
        <source>Add a region first</source>
        <translation>请先添加区域</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="160" />
        <source>Layer scale</source>
        <translation>图层缩放</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="161" />
        <source>Border falloff</source>
        <translation>边界衰减</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="185" />
        <source>Subdivide the regions and bake the timeline's frames into morph targets: the project's Detail mesh</source>
        <translation>细分区域并将时间轴的各帧烘焙为变形目标：项目的“细节”网格</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="186" />
        <source>Bake Maps...</source>
        <translation>烘焙贴图...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="188" />
        <source>Bake the patterns at the timeline's time into a normal map and a displacement map (PNG or EXR) for engines' wrinkle maps</source>
        <translation>将时间轴当前时刻的图案烘焙为法线贴图和置换贴图（PNG 或 EXR），用于引擎的皱纹贴图</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="195" />
        <source>Bake detail maps</source>
        <translation>烘焙细节贴图</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="196" />
        <source>Images (*.png *.exr)</source>
        <translation>图像 (*.png *.exr)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="732" />
        <source>Move pattern layer</source>
        <translation>移动图案图层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="733" />
        <source>Turn pattern layer</source>
        <translation>旋转图案图层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="734" />
        <source>Scale pattern layer</source>
        <translation>缩放图案图层</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="752" />
        <source>Detail maps are written as .png or .exr</source>
        <translation>细节贴图以 .png 或 .exr 写出</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="766" />
        <source>Baking detail maps</source>
        <translation>正在烘焙细节贴图</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="771" />
        <source>Wrote %1 and %2 (%3 texels square; the displacement's full scale is %4 units)</source>
        <translation>已写出 %1 和 %2（%3 纹素见方；置换的满量程为 %4 单位）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="798" />
        <source>Baking detail</source>
        <translation>正在烘焙细节</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="802" />
        <source>Baked %1 frames</source>
        <translation>已烘焙 %1 帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="802" />
        <source>Bake detail: %1 frames</source>
        <translation>烘焙细节：%1 帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/detail_dock.cpp" line="803" />
        <source>Baked %1 frames; %2 vertices added by subdivision. Export the mesh Detail.</source>
        <translation>已烘焙 %1 帧；细分增加了 %2 个顶点。请导出“细节”网格。</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ExportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="126" />
        <source>Export %1</source>
        <translation>导出 %1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="131" />
        <source>Mesh</source>
        <translation>网格</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="135" />
        <source>None: the settings below</source>
        <translation>无：使用下方设置</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="139" />
        <source>%1 (.%2): %3</source>
        <translation>%1（.%2）：%3</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="146" />
        <source>Writes .%1 files: choose a .%1 file name to use it</source>
        <translation>写出 .%1 文件：请选择 .%1 文件名以使用它</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="150" />
        <source>Units, axes, influences, names and blend-shape data as the client expects (docs/formats.md, Presets)</source>
        <translation>按目标程序的要求设置单位、坐标轴、影响数、名称和混合形状数据（docs/formats.md，预设）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="151" />
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="153" />
        <source>Normals</source>
        <translation>法线</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="154" />
        <source>Write vertex normals (smooth ones are computed when the mesh has none)</source>
        <translation>写入顶点法线（网格没有法线时计算平滑法线）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="155" />
        <source>UVs</source>
        <translation>UV</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="156" />
        <source>Write texture coordinates when the mesh has them</source>
        <translation>网格有纹理坐标时写入</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="157" />
        <source>Source vertex ids (glTF)</source>
        <translation>源顶点编号（glTF）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="158" />
        <source>The _MIEN_VERTEX attribute: lets Mien weld the file's UV seams back to the original vertices</source>
        <translation>_MIEN_VERTEX 属性：使 Mien 能把文件中的 UV 接缝焊接回原始顶点</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="159" />
        <source>Sparse blend shapes (glTF)</source>
        <translation>稀疏混合形状（glTF）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="161" />
        <source>Write each blend shape as the vertices it moves, where that makes the file smaller; off writes every vertex's offset, for a reader without sparse accessors</source>
        <translation>在能使文件更小时，只写出每个混合形状移动的顶点；关闭时写出每个顶点的偏移，供不支持稀疏访问器的读取器使用</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="163" />
        <source>Blend-shape normals</source>
        <translation>混合形状法线</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="165" />
        <source>Each blend shape's normal offsets too, so shapes shade as they move</source>
        <translation>同时写出每个混合形状的法线偏移，使形状在变形时着色正确</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="166" />
        <source>Quantize (glTF, KHR_mesh_quantization)</source>
        <translation>量化（glTF，KHR_mesh_quantization）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="169" />
        <source>16-bit positions and offsets, 8-bit normals: about half the size, within 1/65,534 of the head's width; skinned meshes keep float positions</source>
        <translation>16 位位置和偏移、8 位法线：大小约减半，精度为头部宽度的 1/65,534；蒙皮网格保留浮点位置</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="173" />
        <source>4 (Unity, Godot, three.js)</source>
        <translation>4（Unity、Godot、three.js）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="174" />
        <source>8 (Unreal, Blender)</source>
        <translation>8（Unreal、Blender）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="175" />
        <source>Every one (FBX; glTF writes 4)</source>
        <translation>全部（FBX；glTF 写 4 个）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="176" />
        <source>Bones per vertex: the strongest are kept and their weights renormalised</source>
        <translation>每个顶点的骨骼数：保留最强的并重新归一化其权重</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="177" />
        <source>Engine-safe names</source>
        <translation>引擎安全的名称</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="180" />
        <source>Only ASCII letters, digits, _ and - in names, and no mesh named like a bone; ARKit names pass unchanged</source>
        <translation>名称中只含 ASCII 字母、数字、_ 和 -，且网格不与骨骼同名；ARKit 名称保持不变</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="182" />
        <source>Triangulate (FBX)</source>
        <translation>三角化（FBX）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="184" />
        <source>Write Mien's triangles, so the engine shades and deforms the triangles Mien showed</source>
        <translation>写出 Mien 的三角形，使引擎着色和变形的正是 Mien 显示的三角形</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="205" />
        <source>Write</source>
        <translation>写入</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="213" />
        <source>Influences</source>
        <translation>影响数</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="220" />
        <source>The file is read back after writing and the result is reported.</source>
        <translation>写入后会重新读取文件并报告结果。</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ExpressionsDock</name>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="83" />
        <source>Expressions</source>
        <translation>表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="90" />
        <source>Shape</source>
        <translation>形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="90" />
        <source>Weight</source>
        <translation>权重</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="97" />
        <source>The head's blend shapes: double-click a name to rename it; the sliders mix them in the view</source>
        <translation>头部的混合形状：双击名称可重命名；滑块在视图中混合它们</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="114" />
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="114" />
        <source>A new empty shape to sculpt</source>
        <translation>一个新的空形状，用于雕刻</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="115" />
        <source>ARKit-52</source>
        <translation>ARKit-52</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="116" />
        <source>Add the ARKit blend shapes the head lacks (empty), named as captures and engines expect</source>
        <translation>添加头部缺少的 ARKit 混合形状（空），按捕捉和引擎期望的名称命名</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="117" />
        <source>Duplicate</source>
        <translation>复制</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="117" />
        <source>A copy of the current shape</source>
        <translation>当前形状的副本</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="118" />
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="118" />
        <source>Delete the current shape (its clip channels and corrective rules go with it)</source>
        <translation>删除当前形状（其片段通道和修正规则一并删除）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="119" />
        <source>Up</source>
        <translation>向上</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="119" />
        <source>Move the current shape up the list</source>
        <translation>将当前形状在列表中上移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="120" />
        <source>Down</source>
        <translation>向下</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="120" />
        <source>Move the current shape down the list</source>
        <translation>将当前形状在列表中下移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="124" />
        <source>From Files...</source>
        <translation>从文件...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="125" />
        <source>Add shapes from mesh files: the head in other poses (one file per expression, as ICT-FaceKit ships them, named after the file), or another scene's blend shapes</source>
        <translation>从网格文件添加形状：头部的其他姿态（每个表情一个文件，如 ICT-FaceKit 所提供，以文件名命名），或另一个场景的混合形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="138" />
        <source>Sculpt</source>
        <translation>雕刻</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="138" />
        <source>Drag the head in the template view to shape the current shape (tool S)</source>
        <translation>在模板视图中拖动头部以塑造当前形状（工具 S）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="140" />
        <source>How far the surface follows a drag, as a fraction of the head's width</source>
        <translation>拖动时表面跟随的范围（头部宽度的比例）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="142" />
        <source>Radius</source>
        <translation>半径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="144" />
        <source>Smooth (biharmonic)</source>
        <translation>平滑（双调和）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="144" />
        <source>Soft (harmonic)</source>
        <translation>柔和（调和）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="145" />
        <source>Smooth keeps the surface round at the grabbed point; soft falls off faster, with a crease</source>
        <translation>平滑使抓取点处的表面保持圆润；柔和衰减更快，会有折痕</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="146" />
        <source>Falloff</source>
        <translation>衰减</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="147" />
        <source>Symmetric (mirror across the middle)</source>
        <translation>对称（沿中线镜像）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="149" />
        <source>Edits on one side are mirrored to the other (by closest point, for heads that are not exactly symmetric)</source>
        <translation>一侧的编辑镜像到另一侧（按最近点，适用于不完全对称的头部）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="153" />
        <source>Split L/R</source>
        <translation>拆分左/右</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="153" />
        <source>Replace the current shape by its left and right halves, blended across the middle</source>
        <translation>用左右两半替换当前形状，在中线处过渡</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="154" />
        <source>Mirror</source>
        <translation>镜像</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="154" />
        <source>The current shape on the other side of the face (_L to _R)</source>
        <translation>当前形状在脸的另一侧（_L 到 _R）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="155" />
        <source>Corrective</source>
        <translation>修正</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="156" />
        <source>A shape that turns on when the shapes whose sliders are up are all on: sculpt the fix</source>
        <translation>当滑块抬起的形状全部开启时才开启的形状：雕刻修正</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="162" />
        <source>Width of the blend across the middle when splitting, as a fraction of the head's width</source>
        <translation>拆分时中线过渡的宽度（头部宽度的比例）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="164" />
        <source>Split blend</source>
        <translation>拆分过渡</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="173" />
        <source>Load Take...</source>
        <translation>加载表演...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="174" />
        <source>A captured performance (CSV of weights, or Live Link Face): its channels drive the shapes of the same names</source>
        <translation>捕捉的表演（权重 CSV 或 Live Link Face）：其通道驱动同名的形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="175" />
        <source>Play Take</source>
        <translation>播放表演</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="175" />
        <source>Play the performance in the timeline</source>
        <translation>在时间轴中播放表演</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="177" />
        <source>Smoothing of the take's channels (Gaussian sigma, seconds)</source>
        <translation>表演通道的平滑（高斯 sigma，秒）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="180" />
        <source>Smooth (s)</source>
        <translation>平滑（秒）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="183" />
        <source>jawOpen=1.2, mouthSmile_L=0.8</source>
        <translation>jawOpen=1.2, mouthSmile_L=0.8</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="184" />
        <source>Scale channels (or shapes) of the take by name: NAME=GAIN, separated by commas</source>
        <translation>按名称缩放表演的通道（或形状）：名称=增益，以逗号分隔</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="185" />
        <source>Gains</source>
        <translation>增益</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="197" />
        <source>Add shapes from files</source>
        <translation>从文件添加形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="198" />
        <source>Meshes and scenes (%1)</source>
        <translation>网格和场景 (%1)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="212" />
        <source>Load Take</source>
        <translation>加载表演</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="212" />
        <source>Captured performances (*.csv);;All files (*)</source>
        <translation>捕捉的表演 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="282" />
        <source>Shapes of %1 (%2)</source>
        <translation>%1 的形状（%2）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="298" />
        <source>Corrective: on by %1</source>
        <translation>修正形状：由 %1 开启</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="300" />
        <source>Follows its drivers</source>
        <translation>跟随其驱动形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="316" />
        <source>Open a head with blend shapes (or add some)</source>
        <translation>打开带有混合形状的头部（或添加一些）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="389" />
        <source>Add shape %1</source>
        <translation>添加形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="396" />
        <source>Open a head first</source>
        <translation>请先打开头部模型</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="410" />
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/expressions_dock.cpp" line="414" />
        <source>%n shape(s) added</source>
        <translation><numerusform>已添加 %n 个形状</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="415" />
        <source>Refused:</source>
        <translation>已拒绝：</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/expressions_dock.cpp" line="420" />
        <source>Add %n shape(s) from files</source>
        <translation><numerusform>从文件添加 %n 个形状</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="440" />
        <source>The head has every ARKit shape already</source>
        <translation>头部已具备所有 ARKit 形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="445" />
        <source>Add %1 ARKit shapes</source>
        <translation>添加 %1 个 ARKit 形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="446" />
        <source>Added %1 empty ARKit shapes: sculpt them, or transfer them from a template</source>
        <translation>已添加 %1 个空的 ARKit 形状：雕刻它们，或从模板传递</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="462" />
        <source>Duplicate shape as %1</source>
        <translation>复制形状为 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="474" />
        <source>Delete shape %1</source>
        <translation>删除形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="485" />
        <source>Move shape %1</source>
        <translation>移动形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="506" />
        <source>Rename shape %1 to %2</source>
        <translation>将形状 %1 重命名为 %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="530" />
        <source>%1 is part of the corrective %2: delete that first</source>
        <translation>%1 属于修正形状 %2：请先删除它</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="539" />
        <source>The head has %1 or %2 already</source>
        <translation>头部已有 %1 或 %2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="563" />
        <source>Split shape %1</source>
        <translation>拆分形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="565" />
        <source>Split %1 into %1_L and %1_R</source>
        <translation>已将 %1 拆分为 %1_L 和 %1_R</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="578" />
        <source>Mirror shape to %1</source>
        <translation>将形状镜像为 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="580" />
        <source>%1 replaced by the mirror</source>
        <translation>%1 已被镜像替换</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="580" />
        <source>Added %1, the mirror</source>
        <translation>已添加镜像 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="600" />
        <source>Raise the sliders of the two (or more) shapes the corrective fixes, then press Corrective</source>
        <translation>抬起修正所针对的两个（或更多）形状的滑块，然后按“修正”</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="604" />
        <source>%1 exists: sculpt it with its drivers on</source>
        <translation>%1 已存在：在其驱动形状开启时雕刻它</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="612" />
        <source>Add corrective %1</source>
        <translation>添加修正形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="614" />
        <source>%1 turns on with its drivers: sculpt the fix now (they are at 1)</source>
        <translation>%1 随其驱动形状开启：现在雕刻修正（驱动形状为 1）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="623" />
        <source>Choose (or add) the shape to sculpt</source>
        <translation>选择（或添加）要雕刻的形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="673" />
        <source>Sculpting %1: %2 grabbed, %3 following</source>
        <translation>正在雕刻 %1：抓取 %2 个，跟随 %3 个</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="709" />
        <source>Sculpt %1</source>
        <translation>雕刻 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="729" />
        <source>Gains take NAME=NUMBER, not '%1'</source>
        <translation>增益的格式为 名称=数值，而不是 '%1'</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="737" />
        <source>Cannot use %1: %2</source>
        <translation>无法使用 %1：%2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="742" />
        <source>Load take %1</source>
        <translation>加载表演 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="743" />
        <source>%1: %2 of %3 channels drive shapes, %4 frames over %5 s</source>
        <translation>%1：%3 个通道中有 %2 个驱动形状，%4 帧，共 %5 秒</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="752" />
        <source>Not matched: %1</source>
        <translation>未匹配：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="757" />
        <source>Gains naming nothing: %1</source>
        <translation>未对应任何对象的增益：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="761" />
        <source>Did you mean %1 for %2?</source>
        <translation>%2 是否指 %1？</translation>
    </message>
    <message>
        <location filename="../widgets/docks/expressions_dock.cpp" line="779" />
        <source>Take</source>
        <translation>表演</translation>
    </message>
</context>
<context>
    <name>mien::widgets::ImportDialog</name>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="25" />
        <source>Centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="26" />
        <source>Metres</source>
        <translation>米</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="27" />
        <source>Millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="28" />
        <source>Inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="29" />
        <source>Custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="41" />
        <source>Every coordinate is multiplied by this on writing</source>
        <translation>写入时每个坐标都乘以此值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="42" />
        <source>Every coordinate is multiplied by this on reading</source>
        <translation>读取时每个坐标都乘以此值</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="49" />
        <source>Y up (Maya, Unity, glTF)</source>
        <translation>Y 轴向上（Maya、Unity、glTF）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="50" />
        <source>Z up (Blender, 3ds Max, Unreal)</source>
        <translation>Z 轴向上（Blender、3ds Max、Unreal）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="51" />
        <source>The up axis the file gets</source>
        <translation>文件使用的向上轴</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="51" />
        <source>The up axis the file was made with</source>
        <translation>制作文件时使用的向上轴</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="58" />
        <source>Write in</source>
        <translation>写入单位</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="58" />
        <source>File units</source>
        <translation>文件单位</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="59" />
        <source>Scale</source>
        <translation>缩放</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="60" />
        <source>Up axis</source>
        <translation>向上轴</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="81" />
        <source>Template</source>
        <translation>模板</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="82" />
        <source>Target</source>
        <translation>目标</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="83" />
        <source>Result (target with the transferred expressions)</source>
        <translation>结果（带有迁移表情的目标）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="84" />
        <source>Rig (the automatic rig, with its clips)</source>
        <translation>绑定（自动绑定及其动画片段）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="85" />
        <source>Detail (the baked detail patterns, one morph target per frame)</source>
        <translation>细节（烘焙的细节图案，每帧一个变形目标）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="86" />
        <source>Tears (the head with its baked tears)</source>
        <translation>泪水（带有烘焙泪水的头部）</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="91" />
        <source>Import %1</source>
        <translation>导入 %1</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="96" />
        <source>Template: the face with the expressions to copy. Target: the new character head.</source>
        <translation>模板：带有待复制表情的面部。目标：新的角色头部。</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="97" />
        <source>Import as</source>
        <translation>导入为</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="99" />
        <source>Embed in the project file</source>
        <translation>嵌入项目文件</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/io_dialogs.cpp" line="100" />
        <source>Store the mesh inside the .mien file instead of a reference to this file</source>
        <translation>将网格存入 .mien 文件，而不是引用此文件</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkDock</name>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="80" />
        <source>Landmarks</source>
        <translation>特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="87" />
        <source>Landmark</source>
        <translation>特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="92" />
        <source>The active landmark is placed by the next click in a view (Place Landmarks tool, L)</source>
        <translation>下一次在视图中点击时放置当前特征点（放置特征点工具，L）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="101" />
        <source>Auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="101" />
        <source>Place every missing landmark of the active view automatically from the other mesh's, in the background; the doubtful ones are marked and listed first (Ctrl+Shift+L)</source>
        <translation>在后台根据另一网格的特征点自动放置当前视图缺少的所有特征点；可疑的会被标出并排在最前（Ctrl+Shift+L）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="104" />
        <source>Ctrl+Shift+L</source>
        <translation>Ctrl+Shift+L</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="105" />
        <source>Mirror</source>
        <translation>镜像</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="105" />
        <source>Place missing landmarks of the active view from their mirror partners</source>
        <translation>根据镜像对应点为当前视图放置缺失的特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="107" />
        <source>Suggest</source>
        <translation>建议</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="107" />
        <source>Place the active view's missing landmarks from the other mesh, by the alignment of the pairs placed</source>
        <translation>根据已放置特征点对的对齐，从另一个网格为当前视图补齐缺失的特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="108" />
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="115" />
        <source>Import...</source>
        <translation>导入...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="116" />
        <source>Read a landmark file (JSON) for the active view's mesh</source>
        <translation>为当前视图的网格读取特征点文件（JSON）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="117" />
        <source>Export...</source>
        <translation>导出...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="118" />
        <source>Write the active view's landmarks as JSON</source>
        <translation>将当前视图的特征点写为 JSON</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="137" />
        <source>%n landmark(s) placed from the mirror side</source>
        <translation><numerusform>已从镜像侧放置 %n 个特征点</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="141" />
        <source>%n landmark(s) suggested from the alignment</source>
        <translation><numerusform>已根据对齐建议 %n 个特征点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="142" />
        <source>Place at least three landmarks on both meshes first</source>
        <translation>请先在两个网格上各放置至少三个特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="168" />
        <source>Landmark files (*.json *.pp *.csv);;Mien or ICT-FaceKit JSON (*.json);;MeshLab picked points (*.pp);;CSV (*.csv)</source>
        <translation>特征点文件 (*.json *.pp *.csv);;Mien 或 ICT-FaceKit JSON (*.json);;MeshLab 拾取点 (*.pp);;CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="174" />
        <source>Mien landmarks (*.json)</source>
        <translation>Mien 特征点 (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="174" />
        <source>ICT-FaceKit vertex indices (*.json)</source>
        <translation>ICT-FaceKit 顶点索引 (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="175" />
        <source>MeshLab picked points (*.pp)</source>
        <translation>MeshLab 拾取点 (*.pp)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="175" />
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="213" />
        <source>Remove %1</source>
        <translation>移除 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="167" />
        <source>Import landmarks</source>
        <translation>导入特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="108" />
        <source>Remove the selected landmarks from the active view (Delete)</source>
        <translation>从当前视图移除所选特征点（Delete）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="112" />
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="112" />
        <source>Remove every landmark of the active view (Undo brings them back)</source>
        <translation>移除当前视图的全部特征点（撤销可恢复）</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="146" />
        <source>%n landmark(s) removed from the %1</source>
        <translation><numerusform>已从%1移除 %n 个特征点</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="151" />
        <source>%n landmark(s) removed from the %1; Undo brings them back</source>
        <translation><numerusform>已从%1移除 %n 个特征点；撤销可恢复</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="152" />
        <source>The %1 has no landmarks</source>
        <translation>%1没有特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="171" />
        <location filename="../widgets/docks/landmark_dock.cpp" line="186" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="177" />
        <source>Export landmarks</source>
        <translation>导出特征点</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="213" />
        <source>Remove %n landmark(s)</source>
        <translation><numerusform>移除 %n 个特征点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="224" />
        <source>Clear the %1's landmarks</source>
        <translation>清空%1的特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="259" />
        <source>position</source>
        <translation>位置</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="262" />
        <source>%1 (%2 %)</source>
        <translation>%1（%2 %）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="265" />
        <source>Placed automatically, %1 % sure: needs a look (%2)</source>
        <translation>自动放置，可信度 %1 %：需要检查（%2）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="266" />
        <source>Placed automatically, %1 % sure</source>
        <translation>自动放置，可信度 %1 %</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="270" />
        <source>Placed (vertex %1)</source>
        <translation>已放置（顶点 %1）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="270" />
        <source>Not placed</source>
        <translation>未放置</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="281" />
        <source>Template: %1 placed, target: %2 placed</source>
        <translation>模板：已放置 %1 个，目标：已放置 %2 个</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="368" />
        <source>Every landmark is placed on the %1</source>
        <translation>%1上的所有特征点均已放置</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="383" />
        <source>Mirror %n landmark(s)</source>
        <translation><numerusform>镜像 %n 个特征点</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="402" />
        <source>Suggest %n landmark(s)</source>
        <translation><numerusform>建议 %n 个特征点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="413" />
        <source>Open a %1 first</source>
        <translation>请先打开%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="417" />
        <source>Place or import at least 4 landmarks on the %1 first: Auto places the %2's from them</source>
        <translation>请先在%1上放置或导入至少 4 个特征点：自动功能据此放置%2的特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="424" />
        <source>Placing landmarks</source>
        <translation>正在放置特征点</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="431" />
        <source>%n landmark(s) placed automatically</source>
        <translation><numerusform>已自动放置 %n 个特征点</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="432" />
        <source>%n need(s) a look</source>
        <translation><numerusform>%n 个需要检查</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="434" />
        <source>The mouth looks open: the template is fitted with its mouth as it is, so the lips, chin and jaw line need a look</source>
        <translation>嘴看起来是张开的：模板按其嘴的原样拟合，因此需要检查嘴唇、下巴和下颌线</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/landmark_dock.cpp" line="459" />
        <source>Place %n landmark(s) automatically</source>
        <translation><numerusform>自动放置 %n 个特征点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="472" />
        <source>Import landmarks for the %1</source>
        <translation>为%1导入特征点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/landmark_dock.cpp" line="485" />
        <source>The %1 has no landmarks to export</source>
        <translation>%1没有可导出的特征点</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LandmarkTool</name>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="18" />
        <source>Place landmarks</source>
        <translation>放置特征点</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="21" />
        <source>Choose a landmark in the Landmarks panel, then click the surface</source>
        <translation>在特征点面板中选择一个特征点，然后点击表面</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="22" />
        <source>Click to place %1; drag a marker to move it</source>
        <translation>点击放置 %1；拖动标记可移动它</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="33" />
        <source>%1: placed (drag its marker to move it)</source>
        <translation>%1：已放置（拖动标记可移动）</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="33" />
        <source>Click to place %1</source>
        <translation>单击放置 %1</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/landmark_tool.cpp" line="78" />
        <source>Place %1 on the %2</source>
        <translation>在%2上放置 %1</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LassoSelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="166" />
        <source>Lasso select</source>
        <translation>套索选择</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="169" />
        <source>Drag a loop around vertices to select them; Shift adds, Ctrl removes, Escape cancels the loop</source>
        <translation>拖出一个环圈选中其中的顶点；Shift 添加，Ctrl 移除，Esc 取消</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="240" />
        <source>Lasso deselect %1 vertices</source>
        <translation>套索取消选择 %1 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="240" />
        <source>Lasso select %1 vertices</source>
        <translation>套索选择 %1 个顶点</translation>
    </message>
</context>
<context>
    <name>mien::widgets::LayerTool</name>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="22" />
        <source>Move pattern layer</source>
        <translation>移动图案图层</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="25" />
        <source>Drag inside the Detail region's square to move its pattern layer, the ring to turn it, a corner to scale it (Shift turns, Ctrl scales)</source>
        <translation>在细节区域的方框内拖动以移动图案图层，拖动圆环旋转，拖动角点缩放（Shift 旋转，Ctrl 缩放）</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/layer_tool.cpp" line="70" />
        <source>Choose a region in the Detail panel, with the panel shown, to move its pattern layer</source>
        <translation>在“细节”面板（保持显示）中选择一个区域以移动其图案图层</translation>
    </message>
</context>
<context>
    <name>mien::widgets::MainWindow</name>
    <message>
        <location filename="../widgets/main_window.cpp" line="126" />
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="127" />
        <source>Stop the running job; the project stays as it was</source>
        <translation>停止正在运行的任务；项目保持原样</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="147" />
        <location filename="../widgets/main_window.cpp" line="591" />
        <source>Cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="147" />
        <location filename="../widgets/main_window.cpp" line="775" />
        <source>Mien</source>
        <translation>Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="184" />
        <source>Undo History</source>
        <translation>撤销历史</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="187" />
        <source>&lt;start&gt;</source>
        <translation>&lt;开始&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="188" />
        <source>Every change to the project; click a step to go back to it</source>
        <translation>项目的每一次更改；点击某一步可回到该步</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="249" />
        <source>Workflow</source>
        <translation>工作流程</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Landmarks</source>
        <translation>特征点</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Transfer</source>
        <translation>迁移</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Rig</source>
        <translation>绑定</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="279" />
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="289" />
        <source>%n landmark pair(s) on the template and the target</source>
        <translation><numerusform>模板和目标上有 %n 对特征点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="290" />
        <source>Place landmarks named alike on both heads: %1 pairs, %2 needed (Landmarks panel)</source>
        <translation>在两个头部放置同名特征点：已有 %1 对，需要 %2 对（特征点面板）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="295" />
        <source>The fit is current</source>
        <translation>拟合是最新的</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="296" />
        <source>The fit is stale: a head, landmark, mask or pin changed; Fit again</source>
        <translation>拟合已过期：头部、特征点、遮罩或固定点有变化；请重新拟合</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="297" />
        <source>Fit the template to the target (Fit panel, Ctrl+Shift+F)</source>
        <translation>将模板拟合到目标（拟合面板，Ctrl+Shift+F）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="300" />
        <source>The expressions are transferred to the target</source>
        <translation>表情已传递到目标</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="301" />
        <source>Transfer the template's expressions to the target (Transfer panel)</source>
        <translation>将模板的表情传递到目标（传递面板）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="304" />
        <source>The head is rigged</source>
        <translation>头部已绑定</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="304" />
        <source>Rig the head with bones (Bones panel, Ctrl+Shift+R)</source>
        <translation>用骨骼绑定头部（骨骼面板，Ctrl+Shift+R）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="307" />
        <source>Exported since the last change</source>
        <translation>自上次更改后已导出</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="308" />
        <source>Export the result or the rig for your DCC tool or engine (Ctrl+E)</source>
        <translation>为你的 DCC 工具或引擎导出结果或绑定（Ctrl+E）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="329" />
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="356" />
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="357" />
        <source>&amp;Open...</source>
        <translation>打开(&amp;O)...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="361" />
        <source>Open mesh, scene or project</source>
        <translation>打开网格、场景或项目</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="362" />
        <source>Meshes, scenes and projects</source>
        <translation>网格、场景和项目</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="367" />
        <source>Open a head mesh or scene (OBJ, glTF, FBX, DAE, PLY, STL, OFF) or a Mien project</source>
        <translation>打开头部网格或场景（OBJ、glTF、FBX、DAE、PLY、STL、OFF）或 Mien 项目</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="368" />
        <source>&amp;Import...</source>
        <translation>导入(&amp;I)...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="369" />
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="370" />
        <source>Add a mesh to the project as the template or the target, with its units and up axis</source>
        <translation>将网格作为模板或目标加入项目，并指定其单位和向上轴</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="371" />
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="373" />
        <source>Open &amp;Sample Head</source>
        <translation>打开示例头部(&amp;S)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="376" />
        <source>Show the built-in procedural sample head</source>
        <translation>显示内置的程序化示例头部</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="377" />
        <source>&amp;Save Project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="379" />
        <source>Save the project (.mien): meshes by reference, landmarks and options</source>
        <translation>保存项目（.mien）：网格引用、特征点和选项</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="380" />
        <source>Save Project &amp;As...</source>
        <translation>项目另存为(&amp;A)...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="382" />
        <location filename="../widgets/main_window.cpp" line="729" />
        <location filename="../widgets/main_window.cpp" line="785" />
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="382" />
        <location filename="../widgets/main_window.cpp" line="729" />
        <location filename="../widgets/main_window.cpp" line="785" />
        <source>Mien projects (*.mien)</source>
        <translation>Mien 项目 (*.mien)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="386" />
        <source>&amp;Export...</source>
        <translation>导出(&amp;E)...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="387" />
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="388" />
        <source>Write the scene as glTF/GLB, FBX, OBJ, PLY, STL or DAE</source>
        <translation>将场景写为 glTF/GLB、FBX、OBJ、PLY、STL 或 DAE</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="390" />
        <source>&amp;Preferences...</source>
        <translation>首选项(&amp;P)...</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="393" />
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="401" />
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="402" />
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="404" />
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="409" />
        <source>Clear &amp;Selection</source>
        <translation>清除选择(&amp;S)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="412" />
        <source>Clear selection</source>
        <translation>清除选择</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="569" />
        <source>%1 (starting again with the newest settings)</source>
        <translation>%1（以最新设置重新开始）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="766" />
        <source>Exported %1 (%2; %3 kB)</source>
        <translation>已导出 %1（%2；%3 kB）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="334" />
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="339" />
        <source>Tools</source>
        <translation>工具</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="419" />
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="420" />
        <source>&amp;About Mien</source>
        <translation>关于 Mien(&amp;A)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="421" />
        <source>About Mien</source>
        <translation>关于 Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="422" />
        <source>Mien: facial rigging and expression retargeting.
Navigation: Alt+left or middle drag orbits, Alt+middle or Shift+middle pans, the wheel or Alt+right zooms, F frames.</source>
        <translation>Mien：面部绑定与表情重定向。
导航：Alt+左键或中键拖动旋转，Alt+中键或 Shift+中键拖动平移，滚轮或 Alt+右键缩放，F 键框选。</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="442" />
        <source>Undo %1 (Ctrl+Z)</source>
        <translation>撤销 %1（Ctrl+Z）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="442" />
        <source>Redo %1 (Ctrl+Shift+Z)</source>
        <translation>重做 %1（Ctrl+Shift+Z）</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="434" />
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="434" />
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="475" />
        <source>Nothing</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="481" />
        <source>Blend Shape %1</source>
        <translation>混合形状 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="485" />
        <source>%1: offset</source>
        <translation>%1：偏移</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="513" />
        <source>%1 meshes, %2 vertices, %3 faces</source>
        <translation>%1 个网格，%2 个顶点，%3 个面</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="517" />
        <source> | target: %1 vertices, %2 faces</source>
        <translation> | 目标：%1 个顶点，%2 个面</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="532" />
        <source>Nothing selected</source>
        <translation>未选择任何内容</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="534" />
        <source>Face %1 selected</source>
        <translation>已选择面 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="535" />
        <source>%1 faces selected</source>
        <translation>已选择 %1 个面</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="537" />
        <source>Vertex %1 selected</source>
        <translation>已选择顶点 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="539" />
        <source>%1 vertices selected</source>
        <translation>已选择 %1 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="560" />
        <source>Untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="561" />
        <source>%1%2 - Mien</source>
        <translation>%1%2 - Mien</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="572" />
        <source>Another job is running</source>
        <translation>另一个任务正在运行</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="599" />
        <source>Building sample</source>
        <translation>正在生成示例</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="614" />
        <source>Showing the sample head</source>
        <translation>正在显示示例头部</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="616" />
        <source>sample head</source>
        <translation>示例头部</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="625" />
        <source>Opening project</source>
        <translation>正在打开项目</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="627" />
        <location filename="../widgets/main_window.cpp" line="644" />
        <location filename="../widgets/main_window.cpp" line="663" />
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="641" />
        <source>Importing</source>
        <translation>正在导入</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="647" />
        <location filename="../widgets/main_window.cpp" line="648" />
        <source>Import of %1 cancelled</source>
        <translation>已取消导入 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="653" />
        <source>Import %1 as %2</source>
        <translation>将 %1 导入为%2</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="657" />
        <source>the fit</source>
        <translation>拟合</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="658" />
        <source>removed what was made from the old head: %1</source>
        <translation>已移除由旧头部生成的内容：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="661" />
        <source>%n landmark(s), mask edit(s) or pin(s) on vertices the new head lacks dropped</source>
        <translation><numerusform>已丢弃新头部没有的顶点上的 %n 个特征点、遮罩编辑或固定点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="664" />
        <source>Opened %1; %2 (Undo brings them back)</source>
        <translation>已打开 %1；%2（撤销可恢复）</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="681" />
        <source>%n landmark(s)</source>
        <translation><numerusform>%n 个特征点</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="682" />
        <source>%n mask edit(s)</source>
        <translation><numerusform>%n 处遮罩编辑</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/main_window.cpp" line="683" />
        <source>%n correspondence pin(s)</source>
        <translation><numerusform>%n 个对应固定点</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="684" />
        <source>the detail regions</source>
        <translation>细节区域</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="685" />
        <source>the tears</source>
        <translation>泪水</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="686" />
        <source>Replace the %1</source>
        <translation>替换%1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="687" />
        <source>The new %1 numbers its vertices differently from the one it replaces, which has %2.</source>
        <translation>新的%1与被替换者的顶点编号不同，后者带有：%2。</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="691" />
        <source>Clear starts the new head afresh. Keep moves each of them to the new head's vertex nearest its old place (for a re-topology or re-sculpt of the same head, where it was); what has no vertex near goes. Either way the fit and the results made from the old head are removed; Undo brings everything back.</source>
        <translation>“清空”让新头部从头开始。“保留”把每一项移到新头部上离其原位置最近的顶点（适用于同一头部在原位置的重新拓扑或重新雕刻）；附近没有顶点的项将被去掉。无论哪种方式，拟合以及由旧头部生成的结果都会被移除；撤销可恢复一切。</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="695" />
        <source>Clear</source>
        <translation>清空</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="696" />
        <source>Keep</source>
        <translation>保留</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="706" />
        <source>Import mesh or scene</source>
        <translation>导入网格或场景</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="707" />
        <source>Meshes and scenes</source>
        <translation>网格和场景</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="716" />
        <source>Saving</source>
        <translation>正在保存</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="718" />
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="741" />
        <source>Nothing to export</source>
        <translation>没有可导出的内容</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="744" />
        <source>Export scene</source>
        <translation>导出场景</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="745" />
        <source>Scene files</source>
        <translation>场景文件</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="754" />
        <source>Nothing to export: the project has no %1</source>
        <translation>没有可导出的内容：项目中没有%1</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="761" />
        <source>Exporting</source>
        <translation>正在导出</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="775" />
        <source>The project has unsaved changes.</source>
        <translation>项目有未保存的更改。</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="777" />
        <source>Save them first, discard them, or go back to the project?</source>
        <translation>先保存、放弃更改，还是返回项目？</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="812" />
        <source>Restoring</source>
        <translation>正在恢复</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="814" />
        <source>Restored the unsaved work</source>
        <translation>已恢复未保存的工作</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="817" />
        <source>Restore unsaved work</source>
        <translation>恢复未保存的工作</translation>
    </message>
    <message>
        <location filename="../widgets/main_window.cpp" line="818" />
        <source>restored work</source>
        <translation>已恢复的工作</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="36" />
        <source>&amp;Frame Selected</source>
        <translation>框选所选(&amp;F)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="37" />
        <source>Frame the selection, or everything when nothing is selected</source>
        <translation>框选所选内容；未选择时框选全部</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="38" />
        <source>Frame &amp;All</source>
        <translation>框选全部(&amp;A)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="39" />
        <source>&amp;Wireframe on Shaded</source>
        <translation>着色加线框(&amp;W)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="41" />
        <source>&amp;Orthographic</source>
        <translation>正交投影(&amp;O)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="42" />
        <source>&amp;X-Ray</source>
        <translation>X 光(&amp;X)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="43" />
        <source>See through surfaces to what lies behind them</source>
        <translation>透过表面查看其后方的内容</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="44" />
        <source>&amp;Normals</source>
        <translation>法线(&amp;N)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="45" />
        <source>&amp;Bones</source>
        <translation>骨骼(&amp;B)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="47" />
        <source>Draw the skeleton over the surface</source>
        <translation>在表面上绘制骨架</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="48" />
        <source>&amp;Colour By</source>
        <translation>着色依据(&amp;C)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="49" />
        <source>Colour the surface by a per-vertex quantity, with a legend</source>
        <translation>按逐顶点数值为表面着色，并显示图例</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="53" />
        <source>Front View</source>
        <translation>前视图</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="54" />
        <source>Side View</source>
        <translation>侧视图</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="55" />
        <source>Top View</source>
        <translation>顶视图</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="57" />
        <source>&amp;Split View</source>
        <translation>分屏视图(&amp;S)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="59" />
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="60" />
        <source>Template and target side by side</source>
        <translation>模板与目标并排显示</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="62" />
        <source>&amp;Link Cameras</source>
        <translation>联动相机(&amp;L)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="65" />
        <source>Ctrl+L</source>
        <translation>Ctrl+L</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="66" />
        <source>Navigating one view moves the other the same way</source>
        <translation>在一个视图中导航时另一个视图同步移动</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="69" />
        <source>&amp;Panels</source>
        <translation>面板(&amp;P)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="73" />
        <source>&amp;Reset Layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="83" />
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>Select &amp;Vertices</source>
        <translation>选择顶点(&amp;V)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>Select F&amp;aces</source>
        <translation>选择面(&amp;A)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="88" />
        <source>&amp;Brush Select</source>
        <translation>笔刷选择(&amp;B)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Lass&amp;o Select</source>
        <translation>套索选择(&amp;O)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Place &amp;Landmarks</source>
        <translation>放置特征点(&amp;L)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="89" />
        <source>Fix &amp;Correspondence</source>
        <translation>修正对应关系(&amp;C)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>&amp;Pose Bones</source>
        <translation>摆放骨骼(&amp;P)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>Pattern La&amp;yer</source>
        <translation>图案图层(&amp;Y)</translation>
    </message>
    <message>
        <location filename="../widgets/main_window_view.cpp" line="90" />
        <source>&amp;Sculpt Expression</source>
        <translation>雕刻表情(&amp;S)</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PinTool</name>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="15" />
        <source>Fix correspondence</source>
        <translation>修正对应关系</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="18" />
        <source>In the target view: drag a point of the fit to where it belongs; Ctrl+click a pin to remove it</source>
        <translation>在目标视图中：将拟合上的点拖到正确位置；Ctrl+单击图钉将其移除</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="32" />
        <source>Fix the correspondence in the target view</source>
        <translation>请在目标视图中修正对应关系</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="36" />
        <source>Fit first (Correspondence panel)</source>
        <translation>请先拟合（对应关系面板）</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pin_tool.cpp" line="50" />
        <source>Press on the surface</source>
        <translation>请在表面上按下</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PoseTool</name>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="28" />
        <source>Pose bones</source>
        <translation>摆放骨骼</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="31" />
        <source>Select a joint in the Bones panel, then drag a ring around it to turn it (red X, green Y, blue Z)</source>
        <translation>在骨骼面板中选择一个关节，然后拖动其周围的圆环来旋转（红 X，绿 Y，蓝 Z）</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/pose_tool.cpp" line="70" />
        <source>Select a joint in the Bones panel, with the rig shown in the template view</source>
        <translation>请在骨骼面板中选择一个关节，并在模板视图中显示绑定</translation>
    </message>
</context>
<context>
    <name>mien::widgets::PreferencesDialog</name>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="20" />
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="23" />
        <source>System default</source>
        <translation>系统默认</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="30" />
        <source>The language of menus and panels; takes effect when Mien starts next</source>
        <translation>菜单和面板的语言；下次启动 Mien 时生效</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="31" />
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="34" />
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="36" />
        <source>How often unsaved work is written to the recovery file</source>
        <translation>未保存的工作写入恢复文件的频率</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="37" />
        <source>Autosave every</source>
        <translation>自动保存间隔</translation>
    </message>
    <message>
        <location filename="../widgets/dialogs/preferences_dialog.cpp" line="38" />
        <source>A new language applies from the next start.</source>
        <translation>新语言将在下次启动时生效。</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SceneDock</name>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="11" />
        <source>Scene</source>
        <translation>场景</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="15" />
        <source>Item</source>
        <translation>项目</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="15" />
        <source>Details</source>
        <translation>详情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="17" />
        <source>Meshes of the project by role, with their parts, blend shapes, bones and animations</source>
        <translation>按角色列出项目中的网格，及其部件、混合形状、骨骼和动画</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="28" />
        <source>embedded</source>
        <translation>已嵌入</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="32" />
        <source>%L1 vertices</source>
        <translation>%L1 个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="33" />
        <source>%L1 vertices, %L2 faces</source>
        <translation>%L1 个顶点，%L2 个面</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="44" />
        <source>clip, %1 s</source>
        <translation>动画片段，%1 秒</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="35" />
        <source>Blend shapes</source>
        <translation>混合形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/scene_dock.cpp" line="40" />
        <source>Bones</source>
        <translation>骨骼</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SculptTool</name>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="12" />
        <source>Sculpt expression</source>
        <translation>雕刻表情</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="15" />
        <source>Drag a point of the head (or of the selection) to shape the expression; the circle is the region that follows</source>
        <translation>拖动头部（或选区）上的一点来塑造表情；圆圈是跟随的区域</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="27" />
        <source>Sculpt in the template view</source>
        <translation>请在模板视图中雕刻</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/sculpt_tool.cpp" line="32" />
        <source>Press on the head</source>
        <translation>请在头部上按下</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SelectTool</name>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="25" />
        <source>Select vertices</source>
        <translation>选择顶点</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="25" />
        <source>Select faces</source>
        <translation>选择面</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="28" />
        <source>Click to select; Shift+click adds, Ctrl+click removes, a click on empty space clears</source>
        <translation>单击选择；Shift+单击添加，Ctrl+单击移除，单击空白处清除</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="39" />
        <source>Clear selection</source>
        <translation>清除选择</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="52" />
        <source>Deselect vertex %1</source>
        <translation>取消选择顶点 %1</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="52" />
        <source>Select vertex %1</source>
        <translation>选择顶点 %1</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="53" />
        <source>Deselect face %1</source>
        <translation>取消选择面 %1</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/selection_tools.cpp" line="53" />
        <source>Select face %1</source>
        <translation>选择面 %1</translation>
    </message>
</context>
<context>
    <name>mien::widgets::SplitView</name>
    <message>
        <location filename="../widgets/viewport/split_view.cpp" line="49" />
        <source>Template</source>
        <translation>模板</translation>
    </message>
    <message>
        <location filename="../widgets/viewport/split_view.cpp" line="50" />
        <source>Target</source>
        <translation>目标</translation>
    </message>
</context>
<context>
    <name>mien::widgets::TearsDock</name>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="45" />
        <location filename="../widgets/docks/tears_dock.cpp" line="456" />
        <location filename="../widgets/docks/tears_dock.cpp" line="461" />
        <source>Tears</source>
        <translation>泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="77" />
        <source>Left eye</source>
        <translation>左眼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="78" />
        <source>Right eye</source>
        <translation>右眼</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="79" />
        <source>Where new tears start: the eye's lower-lid landmark, else its outer corner</source>
        <translation>新泪水的起点：该眼下眼睑的特征点，否则为外眼角</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="80" />
        <source>Add Shedding Tear</source>
        <translation>添加流淌泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="81" />
        <source>A tear that runs down the skin from the eye (seed section 3.3.2)</source>
        <translation>从眼睛沿皮肤流下的泪水（原文第 3.3.2 节）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="82" />
        <source>Add Drop</source>
        <translation>添加泪滴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="56" />
        <source>The tears of the template view's head</source>
        <translation>模板视图中头部的泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="95" />
        <source>Start From Selection</source>
        <translation>从选择设置起点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="96" />
        <source>Move the tear's start to the first selected vertex (its path is traced down from there)</source>
        <translation>将泪水起点移到第一个选中的顶点（从该处向下追踪路径）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="97" />
        <source>Path From Selection</source>
        <translation>从选择设置路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="98" />
        <source>The selected vertices (select, brush or lasso) become the shedding tear's painted path</source>
        <translation>选中的顶点（选择、画笔或套索）成为流淌泪水的绘制路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="99" />
        <source>Trace Path</source>
        <translation>追踪路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="100" />
        <source>Trace the path down the face from the start again (steepest descent)</source>
        <translation>重新从起点沿面部向下追踪路径（最速下降）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="101" />
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="102" />
        <source>Remove the tear</source>
        <translation>移除泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="114" />
        <source>Shedding tear</source>
        <translation>流淌泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="116" />
        <source>How far the path may run down, as a share of the head's height</source>
        <translation>路径最多向下延伸多远，占头部高度的比例</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="117" />
        <source>Half-width of the path, in hundredths of the head's size</source>
        <translation>路径的半宽，以头部尺寸的百分之一为单位</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="118" />
        <source>Thickness of the water, in hundredths of the head's size</source>
        <translation>水层厚度，以头部尺寸的百分之一为单位</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="121" />
        <source>Share of the top vertices raised at random, then smoothed by moving least squares</source>
        <translation>随机抬高的顶面顶点比例，随后用移动最小二乘平滑</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="124" />
        <source>Seed of the roughness: the same seed gives the same tear</source>
        <translation>粗糙度的随机种子：相同种子得到相同泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="126" />
        <source>Path length</source>
        <translation>路径长度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="127" />
        <source>Width (%)</source>
        <translation>宽度 (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="128" />
        <source>Thickness (%)</source>
        <translation>厚度 (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="131" />
        <source>Roughness (%)</source>
        <translation>粗糙度 (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="132" />
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="139" />
        <source>Drop</source>
        <translation>泪滴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="83" />
        <source>A drop that leaves the eye, runs down the face and falls from the jaw (seed section 3.3.1)</source>
        <translation>离开眼睛、沿面部流下并从下颌滴落的泪滴（原文第 3.3.1 节）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="144" />
        <source>The drop's unit, in hundredths of the head's size</source>
        <translation>泪滴的单位长度，以头部尺寸的百分之一为单位</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="145" />
        <source>The drop's time per second of the clip: how fast it stretches and falls</source>
        <translation>片段每秒对应的泪滴时间：拉长和下落的快慢</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="149" />
        <source>Size (%)</source>
        <translation>大小 (%)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="119" />
        <source>The share of the path the water covers at the start (the seed's s in h = s + c·t)</source>
        <translation>开始时水覆盖路径的比例（h = s + c·t 中的 s）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="120" />
        <source>The share of the path the water covers each second (the seed's c in h = s + c·t)</source>
        <translation>水每秒覆盖路径的比例（h = s + c·t 中的 c）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="129" />
        <source>Covered at start (share)</source>
        <translation>开始时覆盖（比例）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="130" />
        <source>Speed (share/s)</source>
        <translation>速度（比例/秒）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="141" />
        <source>The drop's width (the seed's α)</source>
        <translation>水滴的宽度（原论文的 α）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="142" />
        <source>The drop's height (the seed's β)</source>
        <translation>水滴的高度（原论文的 β）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="143" />
        <source>How fast the drop runs down and falls (the seed's λ)</source>
        <translation>水滴流下和落下的速度（原论文的 λ）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="146" />
        <source>Width</source>
        <translation>宽度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="147" />
        <source>Height</source>
        <translation>高度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="148" />
        <source>Fall speed</source>
        <translation>下落速度</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="150" />
        <source>Rate (×)</source>
        <translation>速率（×）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="159" />
        <source>A clip of the head the tears stay on as it plays (they join it when baked), or the rest shape</source>
        <translation>泪水在播放时附着的头部片段（烘焙时并入该片段），或静止形状</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="160" />
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="166" />
        <source>Bake</source>
        <translation>烘焙</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="168" />
        <source>Bake the timeline's frames into morph targets (the drop's fall on a joint): the project's Tears mesh</source>
        <translation>将时间轴的帧烘焙为变形目标（泪滴的下落由关节承载）：项目的泪水网格</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="169" />
        <source>Load...</source>
        <translation>加载...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="170" />
        <source>Replace the tears with those of a tear file (JSON)</source>
        <translation>用泪水文件（JSON）中的泪水替换当前泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="171" />
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="172" />
        <source>Write the tears to a file, for mien-cli tears --tears</source>
        <translation>将泪水写入文件，供 mien-cli tears --tears 使用</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="179" />
        <location filename="../widgets/docks/tears_dock.cpp" line="516" />
        <source>Load tears</source>
        <translation>加载泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="179" />
        <location filename="../widgets/docks/tears_dock.cpp" line="184" />
        <source>Tear files (*.json)</source>
        <translation>泪水文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="184" />
        <source>Save tears</source>
        <translation>保存泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="212" />
        <source>Tears on %1</source>
        <translation>%1 上的泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="267" />
        <location filename="../widgets/docks/tears_dock.cpp" line="507" />
        <source>Open a head first</source>
        <translation>请先打开头部模型</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="283" />
        <source>the selected vertex</source>
        <translation>选中的顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="286" />
        <source>Place the eyelid_lower_%1 landmark (or eye_outer_%1), or select a vertex to start from</source>
        <translation>请放置特征点 eyelid_lower_%1（或 eye_outer_%1），或选择一个起始顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="302" />
        <source>No tear from %1: %2</source>
        <translation>无法从 %1 生成泪水：%2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="306" />
        <source>Add shedding tear</source>
        <translation>添加流淌泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="306" />
        <source>Add drop</source>
        <translation>添加泪滴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="308" />
        <source>%1 starts at %2</source>
        <translation>%1 从 %2 开始</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="317" />
        <source>Remove tear</source>
        <translation>移除泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="325" />
        <source>Select a tear and a vertex of the template view's head</source>
        <translation>请选择一条泪水和模板视图头部的一个顶点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="330" />
        <source>Move tear start</source>
        <translation>移动泪水起点</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="341" />
        <source>Select a shedding tear first (a drop falls; it has no path)</source>
        <translation>请先选择一条流淌泪水（泪滴是下落的，没有路径）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="345" />
        <source>Paint the path first: select at least 3 vertices of the head (brush or lasso)</source>
        <translation>请先绘制路径：至少选择头部的 3 个顶点（画笔或套索）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="357" />
        <source>Not a path: %1</source>
        <translation>不是有效路径：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="361" />
        <source>Paint tear path</source>
        <translation>绘制泪水路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="371" />
        <source>Trace tear path</source>
        <translation>追踪泪水路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="417" />
        <source>Edit tear: %1</source>
        <translation>编辑泪水：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="428" />
        <source>%1: %2 from vertex %3%4</source>
        <translation>%1：%2，起点顶点 %3%4</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="429" />
        <source>shedding</source>
        <translation>流淌</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="429" />
        <source>drop</source>
        <translation>泪滴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="431" />
        <source>, painted path</source>
        <translation>，绘制路径</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="440" />
        <source>Rest shape (a clip of their own)</source>
        <translation>静止形状（单独的片段）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="449" />
        <source>The saved tears do not fit the template view's mesh</source>
        <translation>保存的泪水与模板视图的网格不匹配</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="450" />
        <source>No tears: choose an eye, then Add Shedding Tear or Add Drop</source>
        <translation>没有泪水：选择一只眼睛，然后点击“添加流淌泪水”或“添加泪滴”</translation>
    </message>
    <message numerus="yes">
        <location filename="../widgets/docks/tears_dock.cpp" line="455" />
        <source>%n tear(s)</source>
        <translation><numerusform>%n 道泪水</numerusform></translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="489" />
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="532" />
        <source>Wrote %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="586" />
        <source>Add a tear first</source>
        <translation>请先添加泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="596" />
        <source>Baking tears</source>
        <translation>正在烘焙泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="600" />
        <source>Baked %1 frames of tears</source>
        <translation>已烘焙 %1 帧泪水</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="601" />
        <source>Bake tears: %1 frames</source>
        <translation>烘焙泪水：%1 帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/tears_dock.cpp" line="601" />
        <source>Baked %1 frames. Export the mesh Tears.</source>
        <translation>已烘焙 %1 帧。请导出“泪水”网格。</translation>
    </message>
</context>
<context>
    <name>mien::widgets::TimelineDock</name>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="17" />
        <source>Timeline</source>
        <translation>时间轴</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="34" />
        <source>To the start</source>
        <translation>到开头</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="35" />
        <source>A frame back</source>
        <translation>后退一帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="36" />
        <source>Play or pause</source>
        <translation>播放或暂停</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="38" />
        <source>A frame on</source>
        <translation>前进一帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="40" />
        <source>Scrub through the clip</source>
        <translation>拖动浏览片段</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="46" />
        <source>The frame shown</source>
        <translation>当前显示的帧</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="49" />
        <source>of</source>
        <translation>/</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="52" />
        <source>The clip's length in frames</source>
        <translation>片段长度（帧）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="58" />
        <source> fps</source>
        <translation> fps</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="59" />
        <source>Frames per second</source>
        <translation>每秒帧数</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="62" />
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="63" />
        <source>Start over at the end of the clip</source>
        <translation>片段结束后从头开始</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="100" />
        <source>Nothing to play</source>
        <translation>无可播放内容</translation>
    </message>
    <message>
        <location filename="../widgets/docks/timeline_dock.cpp" line="108" />
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
</context>
<context>
    <name>mien::widgets::TransferDock</name>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="454" />
        <source>Transfer</source>
        <translation>迁移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="460" />
        <source>Deformation transfer</source>
        <translation>形变迁移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="460" />
        <source>Offsets</source>
        <translation>偏移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="461" />
        <source>Offsets: the template's vertex offsets, turned and scaled locally (the seed's delta method). Deformation transfer: its triangles' deformations</source>
        <translation>偏移：模板的顶点偏移，局部旋转和缩放（原论文的 delta 方法）。变形传递：其三角形的变形</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="463" />
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="465" />
        <source>Transfer All Expressions</source>
        <translation>迁移全部表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="466" />
        <source>Copy every blend shape of the template onto the target as the project's result mesh</source>
        <translation>将模板的所有混合形状复制到目标，作为项目的结果网格</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="469" />
        <source>The expressions; the weight previews the selected one on both views</source>
        <translation>表情列表；权重在两个视图中预览所选表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="474" />
        <source>Weight of the selected expression on the template and the result</source>
        <translation>所选表情在模板和结果上的权重</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="475" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="562" />
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="478" />
        <source>Play the selected expression, neutral to full and back in 2 s, on the Timeline (Space there); Stop returns to the slider's weight</source>
        <translation>在时间轴上播放所选表情，2 秒内从中性到完全再回到中性（时间轴上按空格）；停止后回到滑块的权重</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="488" />
        <source>Colour by motion</source>
        <translation>按运动着色</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="489" />
        <source>Colour both meshes by how far each vertex moves in the selected expression</source>
        <translation>按所选表情中每个顶点的移动距离为两个网格着色</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="491" />
        <source>Colour the template by the self-check</source>
        <translation>按自检结果为模板着色</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="493" />
        <source>Colour the template by how far the target's result, read back onto the fitted template, differs from the fitted template's own (% of the head's size): where the read-out lost motion</source>
        <translation>按目标结果回读到拟合模板后与拟合模板自身结果的差异为模板着色（头部尺寸的 %）：即读出丢失运动之处</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="498" />
        <source>The self-check of the selected expression: no ground truth needed</source>
        <translation>所选表情的自检：无需真值</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="507" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="551" />
        <source>Transfer: %1</source>
        <translation>传递：%1</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="542" />
        <source>Nothing to play: the template has no expressions</source>
        <translation>没有可播放的内容：模板没有表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="549" />
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="587" />
        <source>Result: %1 expressions on the target (export it with File &gt; Export, mesh Result)</source>
        <translation>结果：目标上有 %1 个表情（通过 文件 &gt; 导出，网格选择“结果”导出）</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="589" />
        <source>Fit first, then transfer the expressions</source>
        <translation>请先拟合，再迁移表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="595" />
        <source>The fit is missing or stale: Fit in the Fit panel first</source>
        <translation>拟合缺失或已过期：请先在拟合面板中拟合</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="604" />
        <source>The template has no expressions (blend shapes) to transfer: add some in the Expressions panel, or import a template that has them</source>
        <translation>模板没有可传递的表情（混合形状）：请在表情面板中添加，或导入带有表情的模板</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="611" />
        <source>Transferring</source>
        <translation>正在迁移</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="624" />
        <source>Transferred %1 expressions</source>
        <translation>已迁移 %1 个表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="628" />
        <source>Transfer %1 expressions</source>
        <translation>迁移 %1 个表情</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="643" />
        <source>Self-check: read back from the target, the result differs from the fitted template's by %1 % (eyes), %2 % (mouth), %3 % (rest) of the head's size on average, %4 % at most.</source>
        <translation>自检：从目标回读后，结果与拟合模板的结果平均相差头部尺寸的 %1 %（眼部）、%2 %（嘴部）、%3 %（其余），最大 %4 %。</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="650" />
        <source>Eyes open to %1 % and %2 % of the neutral (fitted template: %3 % and %4 %).</source>
        <translation>双眼张开到中性状态的 %1 % 和 %2 %（拟合模板：%3 % 和 %4 %）。</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="655" />
        <source>The lips pass through each other at %1 points.</source>
        <translation>嘴唇在 %1 个点处相互穿透。</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="671" />
        <source>%1: self-check, % of the head's size</source>
        <translation>%1：自检，头部尺寸的 %</translation>
    </message>
    <message>
        <location filename="../widgets/docks/transfer_docks.cpp" line="673" />
        <location filename="../widgets/docks/transfer_docks.cpp" line="686" />
        <source>%1: motion</source>
        <translation>%1：运动</translation>
    </message>
</context>
<context>
    <name>mien::widgets::Viewport</name>
    <message>
        <location filename="../widgets/viewport/viewport.cpp" line="43" />
        <source>Orbit: Alt+left drag or middle drag. Pan: Alt+middle or Shift+middle drag. Zoom: wheel or Alt+right drag. F frames the scene.</source>
        <translation>旋转：Alt+左键拖动或中键拖动。平移：Alt+中键或 Shift+中键拖动。缩放：滚轮或 Alt+右键拖动。F 键框选场景。</translation>
    </message>
</context>
</TS>