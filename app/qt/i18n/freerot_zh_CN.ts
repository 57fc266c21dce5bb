<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>About</name>
    <message>
        <location filename="../about.py" line="39"/>
        <source>MIT licence. Copyright © 2026 the freerot authors.</source>
        <extracomment>The reverse-DNS id of the .desktop file and the AppStream metainfo under share/.</extracomment>
        <translation>MIT 许可证。版权所有 © 2026 freerot 作者。</translation>
    </message>
    <message>
        <location filename="../about.py" line="76"/>
        <source>Rotation about any axis in 3D, derived step by step: through a point u, along a direction c, by an angle θ.</source>
        <translation>三维空间中绕任意轴的旋转，逐步推导：旋转轴经过点 u，方向为 c，旋转角为 θ。</translation>
    </message>
    <message>
        <location filename="../about.py" line="91"/>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <location filename="../about.py" line="92"/>
        <source>Licence</source>
        <translation>许可证</translation>
    </message>
    <message>
        <location filename="../about.py" line="93"/>
        <source>Following</source>
        <translation>依据</translation>
    </message>
    <message>
        <location filename="../about.py" line="94"/>
        <source>OpenGL renderer</source>
        <translation>OpenGL 渲染器</translation>
    </message>
    <message>
        <location filename="../about.py" line="99"/>
        <source>System</source>
        <translation>系统</translation>
    </message>
    <message>
        <location filename="../about.py" line="128"/>
        <source>About %1</source>
        <translation>关于 %1</translation>
    </message>
    <message>
        <location filename="../about.py" line="163"/>
        <source>&amp;About %1</source>
        <translation>关于 %1(&amp;A)</translation>
    </message>
</context>
<context>
    <name>Accessible</name>
    <message>
        <location filename="../controls/accessible.py" line="36"/>
        <source>%1, %2 component</source>
        <extracomment>The components of a vector field, in order.</extracomment>
        <translation>%1，%2 分量</translation>
    </message>
</context>
<context>
    <name>AngleControl</name>
    <message>
        <location filename="../widgets/angle_control.py" line="28"/>
        <source>Turn from 0 to θ</source>
        <extracomment>The names of the Play modes (the texts of :data:`app.qt.animation.MODES`), for the translation.</extracomment>
        <translation>从 0 转到 θ</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="29"/>
        <source>Spin</source>
        <translation>持续旋转</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="44"/>
        <source>Angle θ</source>
        <translation>角度 θ</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="60"/>
        <location filename="../widgets/angle_control.py" line="133"/>
        <source>▶ Play</source>
        <translation>▶ 播放</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="61"/>
        <location filename="../widgets/angle_control.py" line="95"/>
        <source>Play or pause (Space)</source>
        <translation>播放或暂停（空格键）</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="68"/>
        <source>Turn from 0 to θ: show the turn and stop at θ, the lesson unchanged.
Spin: turn on from the current angle.</source>
        <translation>从 0 转到 θ：演示旋转过程并停在 θ，课件不变。
持续旋转：从当前角度继续旋转。</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="74"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="81"/>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="88"/>
        <source>Angle θ, in degrees</source>
        <translation>角度 θ，单位为度</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="88"/>
        <source>From −360 to 360; Enter applies</source>
        <translation>从 −360 到 360；按回车键应用</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="92"/>
        <source>Angle θ slider, in tenths of a degree</source>
        <translation>角度 θ 滑块，以 0.1° 为单位</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="93"/>
        <source>Left and Right turn by 1°, Up and Down by 0.1°</source>
        <translation>左右方向键每次转 1°，上下方向键每次转 0.1°</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="95"/>
        <location filename="../widgets/angle_control.py" line="134"/>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="96"/>
        <source>Play mode</source>
        <translation>播放方式</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="97"/>
        <source>Speed, in degrees per second</source>
        <translation>速度，单位为度每秒</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="98"/>
        <source>Loop the spin</source>
        <translation>循环旋转</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="133"/>
        <source>⏸ Pause</source>
        <translation>⏸ 暂停</translation>
    </message>
    <message>
        <location filename="../widgets/angle_control.py" line="134"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
</context>
<context>
    <name>Announcer</name>
    <message>
        <location filename="../announcer.py" line="85"/>
        <source>The whole rotation, θ = %1°</source>
        <extracomment>The shortest time between two announcements, in seconds. How long a burst of changes must pause before it is announced, in seconds.</extracomment>
        <translation>整个旋转，θ = %1°</translation>
    </message>
    <message>
        <location filename="../announcer.py" line="88"/>
        <source>Step %1 of %2: %3. θ = %4°</source>
        <translation>第 %1 步，共 %2 步：%3。θ = %4°</translation>
    </message>
</context>
<context>
    <name>AxisEditor</name>
    <message>
        <location filename="../widgets/axis_editor.py" line="178"/>
        <location filename="../widgets/axis_editor.py" line="184"/>
        <location filename="../widgets/axis_editor.py" line="246"/>
        <source>Point u</source>
        <translation>点 u</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="180"/>
        <location filename="../widgets/axis_editor.py" line="189"/>
        <location filename="../widgets/axis_editor.py" line="245"/>
        <source>Direction c</source>
        <translation>方向 c</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="185"/>
        <source>A point on the axis; the arrow keys move it by 0.1</source>
        <translation>轴上的一点；方向键每次移动 0.1</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="190"/>
        <source>The axis direction; any length but zero</source>
        <translation>轴的方向；长度任意但不能为零</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="202"/>
        <source>Along:</source>
        <translation>沿：</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="206"/>
        <source>Direction along %1</source>
        <translation>方向沿 %1</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="208"/>
        <source>Direction c = %1, through the current u</source>
        <translation>方向 c = %1，经过当前的点 u</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="213"/>
        <source>Through two points…</source>
        <translation>经过两点…</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="247"/>
        <source>Point q</source>
        <translation>点 q</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="248"/>
        <source>Orbit point p</source>
        <translation>轨迹点 p</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="251"/>
        <source>%1: %2. The last valid axis is kept.</source>
        <translation>%1：%2。保留上一个有效的旋转轴。</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="290"/>
        <source>unit c = %1</source>
        <translation>单位向量 c = %1</translation>
    </message>
</context>
<context>
    <name>BackwardsPractice</name>
    <message>
        <location filename="../backwards_practice.py" line="480"/>
        <source>Show this mistake</source>
        <extracomment>The exercise a *turn* starts from: no turn at all, about Z through the origin. The gallery mistake offered now by Show this mistake, or None. Gives the point the next *land* exercise marks (a vertex of the model), or None.</extracomment>
        <translation>显示这个错误</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="482"/>
        <source>Turn on this mistake&apos;s ghost in the scene, beside the right turn</source>
        <translation>在场景中打开这个错误的虚影，与正确的转动并列</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="485"/>
        <source>Give the lesson back</source>
        <translation>还原课程</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="486"/>
        <source>Leave the exercise and show the lesson it put aside</source>
        <translation>离开练习，重新显示被搁置的课程</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="541"/>
        <source>Turn by θ = %1° about the axis through u = %2 along c = %3. Where does the marked point p = %4 land? Type x, y and z of M·p: right within %5 of where it lands. The model is shown at rest.</source>
        <translation>绕过 u = %2、沿 c = %3 的轴转动 θ = %1°。标记点 p = %4 落在哪里？输入 M·p 的 x、y、z：与落点相距 %5 以内即为正确。模型以静止姿态显示。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="553"/>
        <source>The grey ghost is the start pose and the ghost marked “target” the end pose. Find the turn from one to the other: set u, c and θ with the window&apos;s axis and angle controls until the model covers the target, then Check. Any u on the axis, −c with −θ, and θ + 360° are right.</source>
        <translation>灰色虚影是起始姿态，标有“目标”的虚影是终止姿态。找出从前者到后者的转动：用窗口的轴和角度控件设置 u、c 和 θ，直到模型与目标重合，然后点“检查”。轴上任意一点 u、−c 配 −θ、以及 θ + 360° 都算正确。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="560"/>
        <source>The turn by θ = %1° about the axis through u = %2 along c = %3 is M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), seven steps applied from step 1, T(−u), to step 7, T(u). One step&apos;s matrix below is wrong: which?</source>
        <translation>绕过 u = %2、沿 c = %3 的轴转动 θ = %1°，即 M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u)，从第 1 步 T(−u) 到第 7 步 T(u) 共七步。下面有一步的矩阵是错的：是哪一步？</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="575"/>
        <source>Your lesson is put aside while you practise: Give the lesson back, or an exercise of the matrix or the angles, shows it again.</source>
        <translation>练习期间，你的课程被暂时搁置：点“还原课程”，或改做矩阵或角度的练习，即可重新显示它。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="601"/>
        <source>Pick the step you think is wrong, then Check.</source>
        <translation>先选出你认为错误的那一步，再点“检查”。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="628"/>
        <source>&lt;b style=&apos;color:%1&apos;&gt;✗ Not right yet.&lt;/b&gt;</source>
        <translation>&lt;b style=&apos;color:%1&apos;&gt;✗ 还不对。&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="633"/>
        <source>&lt;b style=&apos;color:%1&apos;&gt;✓ Right.&lt;/b&gt; %2</source>
        <translation>&lt;b style=&apos;color:%1&apos;&gt;✓ 正确。&lt;/b&gt;%2</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="642"/>
        <source>p does not land there: your point is %1 from where it lands, and within %2 counts.</source>
        <translation>p 不落在那里：你的点与落点相距 %1，相距 %2 以内才算正确。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="652"/>
        <source>That is where p lands with a common mistake: %1.</source>
        <translation>这正是犯了一个常见错误时 p 的落点：%1。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="658"/>
        <source>%1: expected a number, got nothing</source>
        <translation>%1：应为一个数，却什么也没有</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="664"/>
        <source>p lands at %1: the scene now turns the model onto your point.</source>
        <translation>p 落在 %1：场景现在把模型转到你的点上。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="668"/>
        <source>Your turn takes the model onto the target.</source>
        <translation>你的转动把模型带到了目标上。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="674"/>
        <source>Step %1 was changed: %2.</source>
        <translation>第 %1 步被改动了：%2。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="679"/>
        <source>The seven steps then make a common mistake&apos;s matrix: %1.</source>
        <translation>这七步相乘，得到的正是一个常见错误的矩阵：%1。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="695"/>
        <source>The answer is filled in, and the model turned: p is on it.</source>
        <translation>答案已填入，模型也已转动：p 就在它上面。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="700"/>
        <source>The answer is set in the axis and angle controls: u = %1, c = %2, θ = %3°.</source>
        <translation>答案已设置在轴和角度控件中：u = %1，c = %2，θ = %3°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="747"/>
        <source>The scene shows the mistake&apos;s ghost beside the right turn, so this exercise no longer counts.</source>
        <translation>场景在正确的转动旁显示了这个错误的虚影，因此本题不再计分。</translation>
    </message>
</context>
<context>
    <name>BackwardsScene</name>
    <message>
        <location filename="../backwards_practice.py" line="311"/>
        <source>p</source>
        <translation>p</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="311"/>
        <source>your p′</source>
        <translation>你的 p′</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="311"/>
        <source>target</source>
        <translation>目标</translation>
    </message>
</context>
<context>
    <name>Caption</name>
    <message>
        <location filename="../texts.py" line="294"/>
        <source> · steps %1 and %2 swapped, still the rotation</source>
        <translation> · 第 %1 步与第 %2 步对调，仍是这个旋转</translation>
    </message>
    <message>
        <location filename="../texts.py" line="299"/>
        <source> · steps %1 and %2 swapped, see the ghost</source>
        <translation> · 第 %1 步与第 %2 步对调，见虚影</translation>
    </message>
    <message>
        <location filename="../texts.py" line="308"/>
        <source>Rotation by θ = %1° about the axis</source>
        <translation>绕旋转轴旋转 θ = %1°</translation>
    </message>
    <message>
        <location filename="../texts.py" line="315"/>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
</context>
<context>
    <name>ClassicColours</name>
    <message>
        <location filename="../colours.py" line="85"/>
        <source>Classic colours (red, green, blue)</source>
        <translation>经典配色（红、绿、蓝）</translation>
    </message>
    <message>
        <location filename="../colours.py" line="93"/>
        <source>Red, green and blue for X, Y, Z and a, b, c; off, colours that stay apart with every common colour blindness.</source>
        <translation>X、Y、Z 和 a、b、c 用红、绿、蓝；关闭时使用在各种常见色盲下仍能区分的颜色。</translation>
    </message>
</context>
<context>
    <name>ComparePanel</name>
    <message>
        <location filename="../widgets/compare_panel.py" line="134"/>
        <source>All four derivations give the same rotation: they differ from formula (3) by at most %1 ε (ε = 2.2·10⁻¹⁶, relative to the scene&apos;s size). The costs are counted by hand from each method&apos;s formulas: × multiplications, + additions.</source>
        <extracomment>The vertices of a model by its name, or None while its file is not read. Each method&apos;s heading, matrix, measure and cost, as a column of the grid. Methods a row: four side by side, folded to two, then to one, to fit the dock.</extracomment>
        <translation>四种推导给出同一个旋转：它们与公式 (3) 之差至多为 %1 ε（ε = 2.2·10⁻¹⁶，相对于场景的尺寸）。运算量按各方法的公式手工统计：× 为乘法次数，+ 为加法次数。</translation>
    </message>
    <message>
        <location filename="../widgets/compare_panel.py" line="149"/>
        <source>No matrix: §3 moves each point through its cylindrical coordinates. Here it moves %1 points (the model&apos;s vertices), compared with M·p.</source>
        <translation>不用矩阵：§3 通过柱面坐标逐点变换。这里变换了 %1 个点（模型的顶点），并与 M·p 比较。</translation>
    </message>
    <message>
        <location filename="../widgets/compare_panel.py" line="157"/>
        <source>vs formula (3): &lt;b&gt;%1&lt;/b&gt;</source>
        <translation>与公式 (3) 之差：&lt;b&gt;%1&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/compare_panel.py" line="163"/>
        <source>&lt;b&gt;Build:&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;Per point:&lt;/b&gt; %2&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;</source>
        <translation>&lt;b&gt;构造：&lt;/b&gt;%1&lt;br&gt;&lt;b&gt;每个点：&lt;/b&gt;%2&lt;br&gt;&lt;i&gt;%3&lt;/i&gt;</translation>
    </message>
</context>
<context>
    <name>Conventions</name>
    <message>
        <location filename="../commands.py" line="13"/>
        <source>
&lt;h3&gt;Conventions&lt;/h3&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;Right-handed frame.&lt;/b&gt; X × Y = Z: with the right hand, X along the thumb, Y along
the index finger, Z along the middle finger.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;Column vectors.&lt;/b&gt; A point p moves to R·p; with the axis through u it moves to
R·(p − u) + u, which is M·(p, 1) with M = (R t; 0 1) and t = u − R·u.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;Active rotation.&lt;/b&gt; The object turns; the world frame stays.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;Positive sense.&lt;/b&gt; A positive θ turns counter-clockwise when seen from the tip of the
direction c looking back towards u: the right-hand rule, with the thumb along c and the
fingers curling the way the object turns.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;Units.&lt;/b&gt; The app speaks degrees; the freerot library takes radians unless
&lt;code&gt;degrees=True&lt;/code&gt;.&lt;/li&gt;
&lt;/ul&gt;
</source>
        <translation>
&lt;h3&gt;约定&lt;/h3&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;右手坐标系。&lt;/b&gt; X × Y = Z：伸出右手，拇指指向 X，食指指向 Y，中指指向 Z。&lt;/li&gt;
&lt;li&gt;&lt;b&gt;列向量。&lt;/b&gt; 点 p 变为 R·p；当旋转轴经过 u 时，它变为 R·(p − u) + u，即 M·(p, 1)，
其中 M = (R t; 0 1)，t = u − R·u。&lt;/li&gt;
&lt;li&gt;&lt;b&gt;主动旋转。&lt;/b&gt; 物体转动，世界坐标系不动。&lt;/li&gt;
&lt;li&gt;&lt;b&gt;正方向。&lt;/b&gt; 从方向 c 的箭头端回望 u 时，正的 θ 按逆时针方向旋转：即右手定则，
拇指沿 c，其余四指弯曲的方向就是物体转动的方向。&lt;/li&gt;
&lt;li&gt;&lt;b&gt;单位。&lt;/b&gt; 本程序使用角度制；freerot 库使用弧度制，除非指定
&lt;code&gt;degrees=True&lt;/code&gt;。&lt;/li&gt;
&lt;/ul&gt;
</translation>
    </message>
</context>
<context>
    <name>ErrataPanel</name>
    <message>
        <location filename="../widgets/errata_panel.py" line="133"/>
        <source>Formula (3) as printed, for this axis and angle</source>
        <translation>论文印刷的公式 (3)，用于当前的轴和角度</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="135"/>
        <source>P, formula (3) as printed</source>
        <translation>P，原文印刷的公式 (3)</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="137"/>
        <source>Its PᵀP, which a rotation has equal to I</source>
        <translation>它的 PᵀP（旋转矩阵的 PᵀP 应等于 I）</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="138"/>
        <source>P transposed times P</source>
        <translation>P 的转置乘以 P</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="144"/>
        <source>Show the ghost of P: the model as P moves it</source>
        <translation>显示 P 的虚影：按 P 变换后的模型</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="146"/>
        <source>Show the ghost moved by the printed P</source>
        <translation>显示按印刷的 P 移动的虚影</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="152"/>
        <source>X·Y·Z·Z⁻¹·Y⁻¹·X⁻¹ for this axis</source>
        <translation>当前轴的 X·Y·Z·Z⁻¹·Y⁻¹·X⁻¹</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="153"/>
        <source>The printed composite</source>
        <translation>原文印刷的复合变换</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="207"/>
        <source>max |product − I| = %1 ε: every point stays where it is, so the printed order rotates nothing, whatever θ.</source>
        <translation>max |乘积 − I| = %1 ε：每个点都留在原处，所以无论 θ 为何值，按印刷的顺序什么也不旋转。</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="219"/>
        <source>With v&lt;sub&gt;1&lt;/sub&gt; = c and the helper v&lt;sub&gt;2&lt;/sub&gt; = %1:&lt;br&gt;&lt;span style=&apos;color:%2&apos;&gt;✗ printed v&lt;sub&gt;2&lt;/sub&gt;′ = %3, v&lt;sub&gt;1&lt;/sub&gt;·v&lt;sub&gt;2&lt;/sub&gt;′ = %4&lt;/span&gt; — it should be 0;&lt;br&gt;&lt;span style=&apos;color:%5&apos;&gt;✓ correct v&lt;sub&gt;2&lt;/sub&gt;′ = %6, v&lt;sub&gt;1&lt;/sub&gt;·v&lt;sub&gt;2&lt;/sub&gt;′ = %7&lt;/span&gt;.</source>
        <translation>取 v&lt;sub&gt;1&lt;/sub&gt; = c，辅助向量 v&lt;sub&gt;2&lt;/sub&gt; = %1：&lt;br&gt;&lt;span style=&apos;color:%2&apos;&gt;✗ 印刷版 v&lt;sub&gt;2&lt;/sub&gt;′ = %3，v&lt;sub&gt;1&lt;/sub&gt;·v&lt;sub&gt;2&lt;/sub&gt;′ = %4&lt;/span&gt;，本应为 0；&lt;br&gt;&lt;span style=&apos;color:%5&apos;&gt;✓ 正确版 v&lt;sub&gt;2&lt;/sub&gt;′ = %6，v&lt;sub&gt;1&lt;/sub&gt;·v&lt;sub&gt;2&lt;/sub&gt;′ = %7&lt;/span&gt;。</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="241"/>
        <source>P is not a rotation: it stretches and shears the model.</source>
        <translation>P 不是旋转：它使模型伸缩并错切。</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="243"/>
        <source>for this axis the misprint happens to vanish (c2·c3 = c2 + c3).</source>
        <translation>对这条轴，印刷错误恰好不起作用（c2·c3 = c2 + c3）。</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="253"/>
        <source>max |PᵀP − I| = %1 and det P = %2: %3&lt;br&gt;The point p = u + a = %4 is 1 from the axis, and a rotation keeps it 1 away; the printed formula moves it to %5, &lt;b&gt;%6&lt;/b&gt; from the axis.</source>
        <translation>max |PᵀP − I| = %1，det P = %2：%3&lt;br&gt;点 p = u + a = %4 到旋转轴的距离为 1，旋转后应仍为 1；印刷的公式却把它移到 %5，到轴的距离为 &lt;b&gt;%6&lt;/b&gt;。</translation>
    </message>
</context>
<context>
    <name>ErratumView</name>
    <message>
        <location filename="../widgets/errata_panel.py" line="89"/>
        <source>Printed</source>
        <extracomment>Beside the words &quot;Printed&quot; and &quot;Correct&quot;, so that the two differ by more than their ink. The word and mark before each formula: what tells them apart without colour.</extracomment>
        <translation>印刷版</translation>
    </message>
    <message>
        <location filename="../widgets/errata_panel.py" line="89"/>
        <source>Correct</source>
        <translation>正确版</translation>
    </message>
</context>
<context>
    <name>ExerciseSetDialog</name>
    <message>
        <location filename="../quiz_dialog.py" line="42"/>
        <source>The nine entries of R</source>
        <extracomment>What each kind asks for, as the dialog lists it.</extracomment>
        <translation>R 的九个元素</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="43"/>
        <source>The composite&apos;s angles α and β</source>
        <translation>复合变换的角 α 和 β</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="44"/>
        <source>Where a marked point lands</source>
        <translation>标记点落在何处</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="45"/>
        <source>Which of the seven steps is wrong</source>
        <translation>七个步骤中哪一步是错的</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="49"/>
        <source>Moodle XML: a numerical question per answer</source>
        <translation>Moodle XML：每个答案一道数值题</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="52"/>
        <source>Printable sheet, and its answer key beside it</source>
        <translation>可打印的练习纸，另附答案</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="55"/>
        <source>Web page that checks the answers in the browser, offline</source>
        <translation>在浏览器中离线判分的网页</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="61"/>
        <source>Moodle XML (*.xml)</source>
        <translation>Moodle XML (*.xml)</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="62"/>
        <location filename="../quiz_dialog.py" line="63"/>
        <source>Web pages (*.html *.htm)</source>
        <translation>网页 (*.html *.htm)</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="99"/>
        <location filename="../quiz_dialog.py" line="168"/>
        <location filename="../quiz_dialog.py" line="190"/>
        <source>Export exercises</source>
        <translation>导出练习</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="112"/>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="127"/>
        <source>The same seed gives the same exercises, on any machine</source>
        <translation>同一个种子在任何机器上都给出同样的练习</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="140"/>
        <source>Choose…</source>
        <translation>选择…</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="146"/>
        <source>Exercises:</source>
        <translation>练习数：</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="147"/>
        <source>Seed:</source>
        <translation>种子：</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="148"/>
        <source>Find:</source>
        <translation>求：</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="149"/>
        <source>Format:</source>
        <translation>格式：</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="150"/>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="188"/>
        <source>Drawing the figures…</source>
        <translation>正在绘制插图…</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="188"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="203"/>
        <source>Cancelled: nothing was written.</source>
        <translation>已取消：未写入任何文件。</translation>
    </message>
    <message>
        <location filename="../quiz_dialog.py" line="205"/>
        <location filename="../quiz_dialog.py" line="216"/>
        <source>The exercises cannot be exported: %1</source>
        <translation>无法导出练习：%1</translation>
    </message>
</context>
<context>
    <name>FocusCycle</name>
    <message>
        <location filename="../focus_cycle.py" line="101"/>
        <source>Next pane</source>
        <translation>下一个窗格</translation>
    </message>
    <message>
        <location filename="../focus_cycle.py" line="104"/>
        <source>Previous pane</source>
        <translation>上一个窗格</translation>
    </message>
    <message>
        <location filename="../focus_cycle.py" line="177"/>
        <source>%1 panel</source>
        <translation>%1面板</translation>
    </message>
</context>
<context>
    <name>FramePanel</name>
    <message>
        <location filename="../widgets/frame_panel.py" line="52"/>
        <source>A = (a  b  c), the axis frame</source>
        <extracomment>The point p of §4 for a lesson; by default its own, the orbit point, or u + a.</extracomment>
        <translation>A = (a  b  c)，旋转轴坐标系</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="53"/>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="56"/>
        <source>Helper vector v2</source>
        <translation>辅助向量 v2</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="60"/>
        <source>Gram–Schmidt (§3)</source>
        <translation>格拉姆–施密特正交化（§3）</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="66"/>
        <source>Checks</source>
        <translation>检验</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="98"/>
        <source>v2 = %1: %2. Any v2 not parallel to c gives a frame, and the same R. When c moves so that another world axis becomes the most nearly perpendicular, v2 switches to it and a, b turn to another pair about c; the rotation does not change.</source>
        <translation>v2 = %1：%2。任何不与 c 平行的 v2 都能给出一个坐标系，且得到同一个 R。当 c 移动、使另一条世界坐标轴变为与它最接近垂直时，v2 就换成那条轴，a、b 绕 c 转到另一对方向；旋转本身不变。</translation>
    </message>
    <message>
        <location filename="../widgets/frame_panel.py" line="130"/>
        <source>A·Rz(θ)·Aᵀ = formula (3): max difference %1</source>
        <translation>A·Rz(θ)·Aᵀ = 公式 (3)：最大差 %1</translation>
    </message>
</context>
<context>
    <name>Gallery</name>
    <message>
        <location filename="../model_library.py" line="344"/>
        <source>Model gallery</source>
        <translation>模型库</translation>
    </message>
</context>
<context>
    <name>KeyboardAccess</name>
    <message>
        <location filename="../keyboard_access.py" line="76"/>
        <source>3D scene</source>
        <translation>三维场景</translation>
    </message>
    <message>
        <location filename="../keyboard_access.py" line="79"/>
        <source>Space plays, Left and Right turn by 1°, Page Up and Page Down run the steps, U and O pick points, F6 goes to the panels</source>
        <translation>空格键播放，左右方向键每次转 1°，Page Up 和 Page Down 逐步运行，U 和 O 拾取点，F6 切换到面板</translation>
    </message>
    <message>
        <location filename="../keyboard_access.py" line="83"/>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <location filename="../keyboard_access.py" line="86"/>
        <source>Type the orbit point p…</source>
        <translation>输入轨迹点 p…</translation>
    </message>
</context>
<context>
    <name>LandFields</name>
    <message>
        <location filename="../backwards_practice.py" line="179"/>
        <source>Where p lands, %1</source>
        <extracomment>A coordinate left empty, as the core says it. What an answer field holds, as the panel&apos;s other fields (``FIELD_LIMIT`` there). The steps of the composite, as many as the step kind shows. The room between the step matrices&apos; columns and at their brackets, in pixels. The lesson as it was before the first exercise took it over, or None.</extracomment>
        <translation>p 的落点，%1</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="180"/>
        <source>A number, a fraction or a root; Enter checks</source>
        <translation>一个数、分数或根式；按 Enter 检查</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../i18n.py" line="187"/>
        <source>&amp;Language</source>
        <extracomment>The languages offered, by Qt locale name, with each one&apos;s own name for itself. The context of the library&apos;s strings in the translation. A number as the library writes it: not part of a name such as c2 or R3. A CJK font with Latin and Greek letters too, for the scene&apos;s text in Chinese. A hyphen that stands for a minus sign: before a digit, and not inside a word or an exponent (1e-06) or after a closing bracket.</extracomment>
        <translation>语言(&amp;L)</translation>
    </message>
</context>
<context>
    <name>LessonDocument</name>
    <message>
        <location filename="../documents.py" line="32"/>
        <source>freerot lessons (*.json)</source>
        <translation>freerot 课件 (*.json)</translation>
    </message>
    <message>
        <location filename="../documents.py" line="33"/>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location filename="../documents.py" line="34"/>
        <source>Animations (*.gif *.mp4)</source>
        <translation>动画 (*.gif *.mp4)</translation>
    </message>
    <message>
        <location filename="../documents.py" line="37"/>
        <source>The derivation, step by step (the play-through)</source>
        <translation>逐步推导（依次播放各步骤）</translation>
    </message>
    <message>
        <location filename="../documents.py" line="39"/>
        <source>The turn from 0° to θ</source>
        <translation>从 0° 旋转到 θ</translation>
    </message>
    <message>
        <location filename="../documents.py" line="152"/>
        <source>The lesson cannot be opened</source>
        <extracomment>What a lesson shows when its model cannot be.</extracomment>
        <translation>无法打开课件</translation>
    </message>
    <message>
        <location filename="../documents.py" line="175"/>
        <source>Open lesson</source>
        <translation>打开课件</translation>
    </message>
    <message>
        <location filename="../documents.py" line="184"/>
        <source>The lesson&apos;s model is missing</source>
        <translation>课件所用的模型缺失</translation>
    </message>
    <message>
        <location filename="../documents.py" line="186"/>
        <source>%1. The airplane is shown instead; the rest of the lesson is as saved.</source>
        <translation>%1。改为显示飞机模型；课件的其余内容与保存时相同。</translation>
    </message>
    <message>
        <location filename="../documents.py" line="214"/>
        <source>The lesson cannot be saved</source>
        <translation>无法保存课件</translation>
    </message>
    <message>
        <location filename="../documents.py" line="253"/>
        <source>The image cannot be exported</source>
        <translation>无法导出图像</translation>
    </message>
    <message>
        <location filename="../documents.py" line="273"/>
        <source>Drawing the frames…</source>
        <translation>正在绘制各帧…</translation>
    </message>
    <message>
        <location filename="../documents.py" line="273"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../documents.py" line="275"/>
        <location filename="../documents.py" line="321"/>
        <source>Export animation</source>
        <translation>导出动画</translation>
    </message>
    <message>
        <location filename="../documents.py" line="299"/>
        <source>The animation cannot be exported</source>
        <translation>无法导出动画</translation>
    </message>
    <message>
        <location filename="../documents.py" line="309"/>
        <source>Open a lesson</source>
        <translation>打开课件</translation>
    </message>
    <message>
        <location filename="../documents.py" line="315"/>
        <source>Save as</source>
        <translation>另存为</translation>
    </message>
    <message>
        <location filename="../documents.py" line="321"/>
        <source>Animate:</source>
        <translation>动画内容：</translation>
    </message>
    <message>
        <location filename="../documents.py" line="336"/>
        <source>Unsaved changes</source>
        <translation>未保存的更改</translation>
    </message>
    <message>
        <location filename="../documents.py" line="337"/>
        <source>Save the changes to %1?</source>
        <translation>是否保存对 %1 的更改？</translation>
    </message>
</context>
<context>
    <name>LessonHistory</name>
    <message>
        <location filename="../undo.py" line="26"/>
        <source>change of the axis</source>
        <extracomment>Changes of one kind closer together than this, in seconds, are one command. The lesson&apos;s fields by kind of change, each with the words the Edit menu uses.</extracomment>
        <translation>更改旋转轴</translation>
    </message>
    <message>
        <location filename="../undo.py" line="27"/>
        <source>change of the angle</source>
        <translation>更改角度</translation>
    </message>
    <message>
        <location filename="../undo.py" line="28"/>
        <source>change of the model</source>
        <translation>更改模型</translation>
    </message>
    <message>
        <location filename="../undo.py" line="29"/>
        <source>change of the derivation</source>
        <translation>更改推导方法</translation>
    </message>
    <message>
        <location filename="../undo.py" line="30"/>
        <source>change of the step</source>
        <translation>更改步骤</translation>
    </message>
    <message>
        <location filename="../undo.py" line="34"/>
        <source>change of the order of the steps</source>
        <translation>更改步骤的顺序</translation>
    </message>
    <message>
        <location filename="../undo.py" line="36"/>
        <source>change of the orbit point</source>
        <translation>更改轨迹点</translation>
    </message>
    <message>
        <location filename="../undo.py" line="37"/>
        <source>change of the point p</source>
        <translation>更改点 p</translation>
    </message>
    <message>
        <location filename="../undo.py" line="38"/>
        <source>change of what the scene shows</source>
        <translation>更改场景显示内容</translation>
    </message>
    <message>
        <location filename="../undo.py" line="40"/>
        <source>change of the title</source>
        <translation>更改标题</translation>
    </message>
    <message>
        <location filename="../undo.py" line="43"/>
        <source>change of the lesson</source>
        <extracomment>The words for a change of several kinds at once.</extracomment>
        <translation>更改课件</translation>
    </message>
    <message>
        <location filename="../undo.py" line="39"/>
        <source>change of the mistake</source>
        <translation>更改所示的错误</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../window.py" line="180"/>
        <source>steps swapped</source>
        <translation>步骤已交换</translation>
    </message>
    <message>
        <location filename="../window.py" line="181"/>
        <source>XZ plane</source>
        <translation>XZ 平面</translation>
    </message>
    <message>
        <location filename="../window.py" line="176"/>
        <source>fixed</source>
        <translation>不动点</translation>
    </message>
    <message>
        <location filename="../window.py" line="177"/>
        <source>start</source>
        <translation>起始</translation>
    </message>
    <message>
        <location filename="../window.py" line="178"/>
        <source>as printed</source>
        <translation>按印刷公式</translation>
    </message>
    <message>
        <location filename="../docks.py" line="37"/>
        <source>Axis and angle</source>
        <extracomment>Each dock by its stable name, in F6&apos;s order: its area and whether the wheel scrolls it. The lesson&apos;s own fields are turned by the wheel wherever the pointer is: their bar scrolls only while a refusal&apos;s line shows, and then the same wheel that made the refusal must be able to undo it.</extracomment>
        <translation>旋转轴与角度</translation>
    </message>
    <message>
        <location filename="../docks.py" line="38"/>
        <source>Steps</source>
        <translation>步骤</translation>
    </message>
    <message>
        <location filename="../docks.py" line="39"/>
        <source>Frame A</source>
        <translation>坐标系 A</translation>
    </message>
    <message>
        <location filename="../docks.py" line="40"/>
        <source>§1 Plane</source>
        <translation>§1 平面</translation>
    </message>
    <message>
        <location filename="../docks.py" line="41"/>
        <source>Errata</source>
        <translation>勘误</translation>
    </message>
    <message>
        <location filename="../docks.py" line="42"/>
        <source>Practice</source>
        <translation>练习</translation>
    </message>
    <message>
        <location filename="../docks.py" line="43"/>
        <source>Matrix</source>
        <translation>矩阵</translation>
    </message>
    <message>
        <location filename="../docks.py" line="44"/>
        <source>Compare</source>
        <translation>比较</translation>
    </message>
    <message>
        <location filename="../menus.py" line="44"/>
        <source>&amp;File</source>
        <extracomment>The menus of the bar, by the name the window knows them by.</extracomment>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="45"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="46"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="47"/>
        <source>&amp;Model</source>
        <translation>模型(&amp;M)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="48"/>
        <source>&amp;Animation</source>
        <translation>动画(&amp;A)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="49"/>
        <source>&amp;Beyond the paper</source>
        <translation>论文之外(&amp;B)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="50"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="209"/>
        <source>&amp;Open lesson…</source>
        <translation>打开课件(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="213"/>
        <source>&amp;Save lesson</source>
        <translation>保存课件(&amp;S)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="215"/>
        <source>Save lesson &amp;as…</source>
        <translation>课件另存为(&amp;A)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="220"/>
        <source>Export &amp;web page…</source>
        <translation>导出网页(&amp;W)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="226"/>
        <source>Open &amp;model…</source>
        <translation>打开模型(&amp;M)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="232"/>
        <source>Export &amp;image…</source>
        <translation>导出图像(&amp;I)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="237"/>
        <source>Export a&amp;nimation…</source>
        <translation>导出动画(&amp;N)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="242"/>
        <source>Export e&amp;xercises…</source>
        <translation>导出练习(&amp;X)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="247"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="252"/>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="254"/>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="396"/>
        <source>Restore the default layout</source>
        <translation>恢复默认布局</translation>
    </message>
    <message>
        <location filename="../menus.py" line="55"/>
        <source>Ghost of the start pose</source>
        <extracomment>View&apos;s toggles of the lesson&apos;s view options, by the option&apos;s name.</extracomment>
        <translation>初始姿态的虚影</translation>
    </message>
    <message>
        <location filename="../menus.py" line="56"/>
        <source>Orbit circle</source>
        <translation>轨迹圆</translation>
    </message>
    <message>
        <location filename="../menus.py" line="57"/>
        <source>Frame A triad</source>
        <translation>坐标系 A 的三轴</translation>
    </message>
    <message>
        <location filename="../menus.py" line="58"/>
        <source>World axes</source>
        <translation>世界坐标轴</translation>
    </message>
    <message>
        <location filename="../menus.py" line="59"/>
        <source>Formula (3) as printed: the wrong ghost</source>
        <translation>印刷版公式 (3)：错误的虚影</translation>
    </message>
    <message>
        <location filename="../menus.py" line="427"/>
        <source>Axis handles (drag u and the tip; Shift snaps)</source>
        <translation>旋转轴手柄（拖动 u 和箭头端；按住 Shift 对齐）</translation>
    </message>
    <message>
        <location filename="../menus.py" line="490"/>
        <source>Fit the camera</source>
        <translation>调整视角以显示全部</translation>
    </message>
    <message>
        <location filename="../menus.py" line="64"/>
        <source>Look along the axis (down c, from its tip)</source>
        <extracomment>View ▸ Camera&apos;s named views, where the window words them better than the table of views.</extracomment>
        <translation>沿旋转轴观察（从 c 的箭头端向下看）</translation>
    </message>
    <message>
        <location filename="../menus.py" line="65"/>
        <source>Look along X (X towards you)</source>
        <translation>沿 X 轴观察（X 指向你）</translation>
    </message>
    <message>
        <location filename="../menus.py" line="66"/>
        <source>Look along Y (Y towards you)</source>
        <translation>沿 Y 轴观察（Y 指向你）</translation>
    </message>
    <message>
        <location filename="../menus.py" line="67"/>
        <source>Look along Z, from above</source>
        <translation>沿 Z 轴从上方观察</translation>
    </message>
    <message>
        <location filename="../menus.py" line="68"/>
        <source>Isometric</source>
        <translation>等轴测</translation>
    </message>
    <message>
        <location filename="../menus.py" line="501"/>
        <source>Parallel projection</source>
        <translation>平行投影</translation>
    </message>
    <message>
        <location filename="../menus.py" line="465"/>
        <source>Presentation</source>
        <translation>演示模式</translation>
    </message>
    <message>
        <location filename="../menus.py" line="468"/>
        <source>Start the presentation</source>
        <translation>开始演示</translation>
    </message>
    <message>
        <location filename="../menus.py" line="473"/>
        <source>Leave the presentation or the picking</source>
        <translation>退出演示模式或取点</translation>
    </message>
    <message>
        <location filename="../menus.py" line="328"/>
        <source>&amp;Gallery…</source>
        <translation>模型库(&amp;G)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="73"/>
        <source>Pick the axis point u on the model</source>
        <extracomment>Model&apos;s ways of picking a point on the model, by the picker&apos;s mode.</extracomment>
        <translation>在模型上选取轴上的点 u</translation>
    </message>
    <message>
        <location filename="../menus.py" line="74"/>
        <source>Pick the orbit point on the model</source>
        <translation>在模型上选取轨迹点</translation>
    </message>
    <message>
        <location filename="../menus.py" line="75"/>
        <source>Pick two points for the axis</source>
        <translation>选取两点确定旋转轴</translation>
    </message>
    <message>
        <location filename="../menus.py" line="78"/>
        <source>Pick the point p of §1 and §4 on the model</source>
        <translation>在模型上选取 §1 和 §4 所用的点 p</translation>
    </message>
    <message>
        <location filename="../menus.py" line="340"/>
        <source>Put u at the model&apos;s centre</source>
        <translation>把 u 移到模型中心</translation>
    </message>
    <message>
        <location filename="../menus.py" line="350"/>
        <source>Open a model file…</source>
        <translation>打开模型文件…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="354"/>
        <source>Recent model files</source>
        <translation>最近的模型文件</translation>
    </message>
    <message>
        <location filename="../menus.py" line="264"/>
        <source>Play / pause</source>
        <translation>播放 / 暂停</translation>
    </message>
    <message>
        <location filename="../menus.py" line="270"/>
        <source>Step back 1°</source>
        <translation>后退 1°</translation>
    </message>
    <message>
        <location filename="../menus.py" line="275"/>
        <source>Step forward 1°</source>
        <translation>前进 1°</translation>
    </message>
    <message>
        <location filename="../menus.py" line="280"/>
        <source>Step back 10°</source>
        <translation>后退 10°</translation>
    </message>
    <message>
        <location filename="../menus.py" line="285"/>
        <source>Step forward 10°</source>
        <translation>前进 10°</translation>
    </message>
    <message>
        <location filename="../menus.py" line="290"/>
        <source>Reset the angle to 0°</source>
        <translation>角度归零</translation>
    </message>
    <message>
        <location filename="../menus.py" line="296"/>
        <source>Next step</source>
        <translation>下一步</translation>
    </message>
    <message>
        <location filename="../menus.py" line="299"/>
        <source>Previous step</source>
        <translation>上一步</translation>
    </message>
    <message>
        <location filename="../menus.py" line="304"/>
        <source>Play through the steps</source>
        <translation>依次播放各步骤</translation>
    </message>
    <message>
        <location filename="../menus.py" line="313"/>
        <source>&amp;Two turns make one…</source>
        <translation>两次旋转合为一次(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="318"/>
        <source>From &amp;matrix to axis…</source>
        <translation>由矩阵求旋转轴(&amp;M)…</translation>
    </message>
    <message>
        <location filename="../menus.py" line="194"/>
        <source>&amp;Conventions</source>
        <translation>约定(&amp;C)</translation>
    </message>
    <message>
        <location filename="../scene_input.py" line="87"/>
        <source>Not changed: %1</source>
        <extracomment>How often a drag of a handle is applied at most: once a frame.</extracomment>
        <translation>未更改：%1</translation>
    </message>
    <message>
        <location filename="../far_model.py" line="53"/>
        <source>The model is far from the axis</source>
        <translation>模型离轴太远</translation>
    </message>
    <message>
        <location filename="../far_model.py" line="55"/>
        <source>%1 lies %2 from the axis and is %3 across: beside its orbit it is too small to see. Put the axis point u at the model&apos;s centre, %4? Model &gt; Put u at the model&apos;s centre does it later too.</source>
        <translation>%1 离轴 %2，大小只有 %3：与它的轨道相比，它小得看不见。把轴上的点 u 移到模型中心 %4 吗？以后也可以用“模型 &gt; 把 u 移到模型中心”。</translation>
    </message>
    <message>
        <location filename="../far_model.py" line="71"/>
        <source>Put u at its centre</source>
        <translation>把 u 移到它的中心</translation>
    </message>
    <message>
        <location filename="../far_model.py" line="73"/>
        <source>Keep u</source>
        <translation>保留 u</translation>
    </message>
    <message>
        <location filename="../commands.py" line="87"/>
        <source>freerot conventions</source>
        <extracomment>How far the arrow keys turn the angle, and with Shift.</extracomment>
        <translation>freerot 的约定</translation>
    </message>
    <message>
        <location filename="../status.py" line="56"/>
        <source>Axis through u = %1 along c = %2   ·   θ = %3°   ·   model: %4</source>
        <translation>旋转轴经过 u = %1，方向 c = %2   ·   θ = %3°   ·   模型：%4</translation>
    </message>
    <message>
        <location filename="../window.py" line="344"/>
        <source>%1[*] — freerot</source>
        <translation>%1[*] — freerot</translation>
    </message>
    <message>
        <location filename="../menus.py" line="392"/>
        <source>&amp;Panels</source>
        <translation>面板(&amp;P)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="444"/>
        <source>&amp;Camera</source>
        <translation>相机(&amp;C)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="448"/>
        <source>Presented &amp;panel</source>
        <translation>演示面板(&amp;P)</translation>
    </message>
    <message>
        <location filename="../menus.py" line="517"/>
        <source>Steps and matrix</source>
        <translation>步骤与矩阵</translation>
    </message>
    <message>
        <location filename="../menus.py" line="533"/>
        <source>Next panel large</source>
        <translation>下一个放大面板</translation>
    </message>
    <message>
        <location filename="../menus.py" line="538"/>
        <source>Previous panel large</source>
        <translation>上一个放大面板</translation>
    </message>
    <message>
        <location filename="../menus.py" line="544"/>
        <source>Larger type</source>
        <translation>放大字号</translation>
    </message>
    <message>
        <location filename="../menus.py" line="549"/>
        <source>Smaller type</source>
        <translation>缩小字号</translation>
    </message>
    <message>
        <location filename="../window.py" line="179"/>
        <source>mistake</source>
        <translation>错误</translation>
    </message>
    <message>
        <location filename="../mistakes_menu.py" line="27"/>
        <source>Mistakes</source>
        <translation>常见错误</translation>
    </message>
    <message>
        <location filename="../mistakes_menu.py" line="25"/>
        <source>Common &amp;mistakes</source>
        <extracomment>The submenu&apos;s title, its first entry and the panel&apos;s title, in the window&apos;s context.</extracomment>
        <translation>常见错误(&amp;M)</translation>
    </message>
    <message>
        <location filename="../mistakes_menu.py" line="26"/>
        <source>&amp;None</source>
        <translation>无(&amp;N)</translation>
    </message>
</context>
<context>
    <name>MatrixPanel</name>
    <message>
        <location filename="../widgets/matrix_panel.py" line="146"/>
        <source>Exact values (√3/2, 1/3)</source>
        <translation>精确值（√3/2、1/3）</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="149"/>
        <source>Where c is whole numbers and θ a multiple of 15°, R and M show their entries exactly</source>
        <translation>当 c 的分量为整数且 θ 为 15° 的倍数时，R 和 M 的元素以精确值显示</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="368"/>
        <source>Exact values need sympy: pip install &apos;freerot[exact]&apos;</source>
        <translation>精确值需要 sympy：pip install &apos;freerot[exact]&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="57"/>
        <source>Gimbal lock: Y = ±90°, so only Z ∓ X is defined; X is set to 0.</source>
        <translation>万向节锁：Y = ±90°，只有 Z ∓ X 有定义；X 取 0。</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="137"/>
        <location filename="../widgets/matrix_panel.py" line="329"/>
        <source>R = rotation (3×3)</source>
        <extracomment>How many lessons&apos; exact entries the panel keeps. Whether the parts stand one under another (:meth:`set_stacked`). The exact entries shown, or None for decimals: the folds refit when they change. Folds of 1: formula (3) on two lines an entry; 2: each readout under its name too; 3: exact entries tight, (1+√3)/3; 4: each exact entry on two lines.</extracomment>
        <translation>R = 旋转矩阵（3×3）</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="144"/>
        <source>R</source>
        <translation>R</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="173"/>
        <location filename="../widgets/matrix_panel.py" line="330"/>
        <source>M = (R  t; 0  1), t = u − R·u</source>
        <extracomment>Exact entries found, by (direction, angle, point): sympy takes milliseconds each.</extracomment>
        <translation>M = (R  t; 0  1)，t = u − R·u</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="175"/>
        <source>M</source>
        <translation>M</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="185"/>
        <source>Formula (3), corrected: R in c and θ</source>
        <translation>公式 (3)（已更正）：用 c 和 θ 表示的 R</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="212"/>
        <source>The same rotation, read other ways</source>
        <translation>同一旋转的其他表示</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="226"/>
        <source>Quaternion (w, x, y, z):</source>
        <translation>四元数 (w, x, y, z)：</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="227"/>
        <source>Rotation vector θ·c (rad):</source>
        <translation>旋转向量 θ·c（弧度）：</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="228"/>
        <source>Axis and angle of R:</source>
        <translation>R 的旋转轴与角度：</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="229"/>
        <source>Euler XYZ (extrinsic):</source>
        <translation>欧拉角 XYZ（外旋）：</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="233"/>
        <source>Copy as:</source>
        <translation>复制为：</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="235"/>
        <source>Plain text</source>
        <translation>纯文本</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="238"/>
        <source>Copy R, M and t to the clipboard as %1, with every digit</source>
        <translation>将 R、M 和 t 以 %1 格式完整复制到剪贴板</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="240"/>
        <source>Copy as %1</source>
        <translation>复制为 %1</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="329"/>
        <source>R, the whole turn</source>
        <translation>R，整体旋转</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="330"/>
        <source>M, the whole turn</source>
        <translation>M，整体旋转</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="394"/>
        <source>The whole rotation; the scene is at step %1 of %2 (see Steps).</source>
        <translation>整体旋转；场景处于第 %1 步（共 %2 步，见“步骤”）。</translation>
    </message>
    <message>
        <location filename="../widgets/matrix_panel.py" line="218"/>
        <location filename="../widgets/matrix_panel.py" line="415"/>
        <source>%1° about %2</source>
        <translation>绕 %2 旋转 %1°</translation>
    </message>
</context>
<context>
    <name>MatrixToAxisDialog</name>
    <message>
        <location filename="../two_turns.py" line="545"/>
        <source>From matrix to axis</source>
        <translation>由矩阵求旋转轴</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="552"/>
        <source>Paste a 4×4 rigid motion, a 3×4 [R | t], or a 3×3 rotation R with its translation t below, as numpy, MATLAB or a spreadsheet print them. The axis, the angle and the slide along the axis are found from it; a matrix that is no rigid motion is refused with the reason.</source>
        <translation>粘贴一个 4×4 刚体运动矩阵、一个 3×4 的 [R | t]，或一个 3×3 旋转矩阵 R 并在下方填写其平移 t，格式可以是 numpy、MATLAB 或电子表格的输出。由此求出旋转轴、旋转角以及沿轴的滑移；不是刚体运动的矩阵会被拒绝，并说明原因。</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="560"/>
        <location filename="../two_turns.py" line="566"/>
        <source>M, or R</source>
        <translation>M 或 R</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="568"/>
        <source>Rows on lines, numbers apart by spaces or commas, or what freerot matrix, numpy or MATLAB print</source>
        <translation>每行一行矩阵，数字之间用空格或逗号分隔；也可粘贴 freerot matrix、numpy 或 MATLAB 的输出</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="577"/>
        <source>t (with a 3×3 R)</source>
        <translation>t（配合 3×3 的 R）</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="580"/>
        <source>t, with a 3×3 R</source>
        <translation>t（配合 3×3 的 R）</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="583"/>
        <source>Find the axis</source>
        <translation>求旋转轴</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="587"/>
        <source>Take the lesson&apos;s matrix</source>
        <translation>取课件的矩阵</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="627"/>
        <source>Not a rigid motion: %1.</source>
        <translation>不是刚体运动：%1。</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="630"/>
        <source>Not read: %1.</source>
        <translation>无法读取：%1。</translation>
    </message>
</context>
<context>
    <name>MatrixView</name>
    <message>
        <location filename="../controls/matrix_view.py" line="252"/>
        <source>%1, %2 by %3 matrix</source>
        <extracomment>The keys that move between a matrix&apos;s entries, as (rows, columns) to move by. Room for the brackets, left and right, and above and below the entries. Between columns: as ever, and for folded exact entries, which stand closer. How the exact entries are spelt to fit a narrow dock (:func:`folded_entry`). The entries as given, and as shown (folded). Column widths that only widen while numbers are shown, so that a value one digit longer does not lay the dock out again each frame. The room between columns and at the brackets (:meth:`set_room`).</extracomment>
        <translation>%1，%2 行 %3 列矩阵</translation>
    </message>
    <message>
        <location filename="../controls/matrix_view.py" line="254"/>
        <source>%1, row %2, column %3, %4</source>
        <translation>%1，第 %2 行，第 %3 列，%4</translation>
    </message>
</context>
<context>
    <name>MistakePanel</name>
    <message>
        <location filename="../widgets/mistake_panel.py" line="179"/>
        <source>Mistake:</source>
        <extracomment>The reading shown now, or None without a mistake (or without its second turn).</extracomment>
        <translation>错误：</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="181"/>
        <source>The common mistake shown</source>
        <translation>所示的常见错误</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="182"/>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="204"/>
        <source>W, the mistake&apos;s matrix (marked where it differs)</source>
        <translation>W，错误给出的矩阵（不同之处已标出）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="206"/>
        <source>W, the mistake&apos;s matrix</source>
        <translation>W，错误给出的矩阵</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="208"/>
        <location filename="../widgets/mistake_panel.py" line="209"/>
        <source>M, the right matrix</source>
        <translation>M，正确的矩阵</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="242"/>
        <source>This mistake needs a second turn: open Beyond the paper ▸ Two turns make one, whose M₂ follows the lesson&apos;s turn M₁.</source>
        <translation>这个错误需要第二次旋转：请打开“论文之外 ▸ 两次旋转合为一次”，其中 M₂ 接在课件的旋转 M₁ 之后。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="256"/>
        <source>For this axis this mistake gives the right matrix: %1</source>
        <translation>对这条轴，这个错误恰好给出正确的矩阵：%1</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="270"/>
        <source>%1 of the 16 entries differ: the ghost in the scene is where W puts the model.</source>
        <translation>16 个元素中有 %1 个不同：场景中的虚影就是 W 把模型移到的位置。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="281"/>
        <source>Choose a common mistake to see its wrong matrix beside the right one, and its pose as a second ghost in the scene.</source>
        <translation>选择一个常见错误，即可看到它的错误矩阵与正确矩阵并列，并在场景中以第二个虚影显示它给出的姿态。</translation>
    </message>
</context>
<context>
    <name>ModelLibrary</name>
    <message>
        <location filename="../model_library.py" line="174"/>
        <source>%1 (%2 triangles)</source>
        <extracomment>The gallery&apos;s pictures of the built-in models, drawn at its first opening.</extracomment>
        <translation>%1（%2 个三角形）</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="176"/>
        <source>%1 (%2 triangles; %3 while it moves)</source>
        <translation>%1（%2 个三角形；运动时 %3 个）</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="232"/>
        <source>Reading %1…</source>
        <translation>正在读取 %1…</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="232"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="234"/>
        <source>Open model</source>
        <translation>打开模型</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="294"/>
        <source>Open a model</source>
        <translation>打开模型</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="296"/>
        <source>Meshes (%1)</source>
        <translation>网格 (%1)</translation>
    </message>
    <message>
        <location filename="../model_library.py" line="302"/>
        <source>The model cannot be opened</source>
        <translation>无法打开模型</translation>
    </message>
</context>
<context>
    <name>Models</name>
    <message>
        <location filename="../texts.py" line="268"/>
        <source>Airplane</source>
        <extracomment>The built-in models&apos; names.</extracomment>
        <translation>飞机</translation>
    </message>
    <message>
        <location filename="../texts.py" line="269"/>
        <source>Ant</source>
        <translation>蚂蚁</translation>
    </message>
    <message>
        <location filename="../texts.py" line="270"/>
        <source>Die</source>
        <translation>骰子</translation>
    </message>
    <message>
        <location filename="../texts.py" line="271"/>
        <source>Letter F</source>
        <translation>字母 F</translation>
    </message>
    <message>
        <location filename="../texts.py" line="272"/>
        <source>Chair</source>
        <translation>椅子</translation>
    </message>
</context>
<context>
    <name>OrbitPointDialog</name>
    <message>
        <location filename="../widgets/axis_editor.py" line="113"/>
        <location filename="../widgets/axis_editor.py" line="120"/>
        <source>Orbit point p</source>
        <translation>轨迹点 p</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="121"/>
        <source>The arrow keys move it by 0.1</source>
        <translation>方向键每次移动 0.1</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="123"/>
        <source>p:</source>
        <translation>p：</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="128"/>
        <source>Farthest vertex</source>
        <translation>最远的顶点</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="131"/>
        <source>Follow the model&apos;s vertex farthest from the axis, as at the start</source>
        <translation>跟随模型上离轴最远的顶点，与开始时相同</translation>
    </message>
</context>
<context>
    <name>PlanePanel</name>
    <message>
        <location filename="../widgets/plane_panel.py" line="136"/>
        <source>§1: the turn in the plane perpendicular to c</source>
        <translation>§1：在垂直于 c 的平面内的旋转</translation>
    </message>
    <message>
        <location filename="../widgets/plane_panel.py" line="139"/>
        <source>Looking down the axis (View ▸ Look along the axis, key A), every point turns in its own plane, through its foot on the axis and perpendicular to c. In the frame (a, b) of that plane the turn is §1&apos;s rotation of a point in a plane; the third coordinate Z, along c, does not change.</source>
        <translation>沿旋转轴向下看（视图 ▸ 沿旋转轴观察，按键 A），每个点都在自己的平面内旋转，该平面经过此点在轴上的垂足并垂直于 c。在该平面的坐标系 (a, b) 中，这一旋转就是 §1 中平面内一点的旋转；沿 c 的第三个坐标 Z 不变。</translation>
    </message>
    <message>
        <location filename="../widgets/plane_panel.py" line="191"/>
        <source>p = %1, in the frame (a, b, c) at u: (X, Y, Z) = %2; its distance from the axis r = %3.</source>
        <translation>p = %1，在以 u 为原点的坐标系 (a, b, c) 中：(X, Y, Z) = %2；它到旋转轴的距离 r = %3。</translation>
    </message>
    <message>
        <location filename="../widgets/plane_panel.py" line="209"/>
        <source>θ = %1°, Z = %2 kept. Back in the world, A·(X′, Y′, Z) + u = %3, and the 4×4 matrix M moves p to %4: they differ by %5.</source>
        <translation>θ = %1°，Z = %2 保持不变。回到世界坐标系，A·(X′, Y′, Z) + u = %3，而 4×4 矩阵 M 把 p 移到 %4：两者相差 %5。</translation>
    </message>
</context>
<context>
    <name>PointInFrame</name>
    <message>
        <location filename="../controls/point_in_frame.py" line="18"/>
        <source>§3 calls v1 the new X axis, v2′ the new Y and v3 = v1 × v2′ the new Z. This app, like §5, puts the axis last: c = v1 is the new Z, and a = v2′/|v2′|, b = c × a = v3 span the plane of the turn. So (a, b, c) is §3&apos;s (Y, Z, X) renamed in turn, still right-handed, and (X, Y, Z) here are §3&apos;s (y, z, x).</source>
        <translation>§3 把 v1 称为新的 X 轴，v2′ 为新的 Y 轴，v3 = v1 × v2′ 为新的 Z 轴。本程序与 §5 一样把旋转轴放在最后：c = v1 是新的 Z 轴，a = v2′/|v2′| 与 b = c × a = v3 张成旋转所在的平面。因此 (a, b, c) 是 §3 的 (Y, Z, X) 依次改名而来，仍是右手系，这里的 (X, Y, Z) 即 §3 的 (y, z, x)。</translation>
    </message>
    <message>
        <location filename="../controls/point_in_frame.py" line="47"/>
        <source>§4: a point p in the frame A, and back</source>
        <translation>§4：点 p 在坐标系 A 中的坐标，以及变换回来</translation>
    </message>
    <message>
        <location filename="../controls/point_in_frame.py" line="67"/>
        <source>Draw p&apos;s coordinates along a, b and c in the scene</source>
        <translation>在场景中画出 p 沿 a、b、c 的坐标</translation>
    </message>
    <message>
        <location filename="../controls/point_in_frame.py" line="66"/>
        <location filename="../controls/point_in_frame.py" line="68"/>
        <source>Draw p&apos;s coordinates in the scene</source>
        <translation>在场景中画出 p 的坐标</translation>
    </message>
    <message>
        <location filename="../controls/point_in_frame.py" line="70"/>
        <source>§3&apos;s names and §5&apos;s</source>
        <translation>§3 与 §5 的命名</translation>
    </message>
    <message>
        <location filename="../controls/point_in_frame.py" line="100"/>
        <source>Back through (2): max |A·x + u − p| = %1. A is orthonormal, so Aᵀ undoes A: (1) and (2) are inverse.</source>
        <translation>经 (2) 变换回来：max |A·x + u − p| = %1。A 是正交矩阵，所以 Aᵀ 抵消 A：(1) 与 (2) 互为逆变换。</translation>
    </message>
</context>
<context>
    <name>Practice</name>
    <message>
        <location filename="../texts.py" line="239"/>
        <source>%1 is not right: it comes from %2.</source>
        <extracomment>A practice verdict: which entry, where it comes from, and a hint. An answer refused for its length before it is read. An answer that is not a number.</extracomment>
        <translation>%1 不正确：它应由 %2 得出。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="258"/>
        <source>%1: expected a number such as %2, got %3</source>
        <translation>%1：应输入一个数，例如 %2，实际输入为 %3</translation>
    </message>
    <message>
        <location filename="../texts.py" line="248"/>
        <source>%1: expected a number of at most %2 characters, got %3 characters</source>
        <translation>%1：应输入不超过 %2 个字符的数，实际输入了 %3 个字符</translation>
    </message>
</context>
<context>
    <name>PracticePanel</name>
    <message>
        <location filename="../widgets/practice_panel.py" line="64"/>
        <source>the matrix R</source>
        <extracomment>What an answer field holds: more than is read, so that a long answer is refused by its length rather than cut to one that reads, and little enough that Qt lays out a pasted page, cut to it, at once (32 767 characters, Qt&apos;s default, took 100 ms a field to draw).</extracomment>
        <translation>矩阵 R</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="65"/>
        <source>the composite&apos;s α and β</source>
        <translation>复合旋转中的 α 和 β</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="66"/>
        <source>where does it land</source>
        <translation>它落在哪里</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="67"/>
        <source>the turn, from two poses</source>
        <translation>由两个姿态求转动</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="68"/>
        <source>which step is wrong</source>
        <translation>哪一步错了</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="161"/>
        <location filename="../widgets/practice_panel.py" line="166"/>
        <source>Find</source>
        <translation>求</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="166"/>
        <source>What the exercise asks for</source>
        <translation>练习要求求出的内容</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="172"/>
        <source>Round numbers</source>
        <translation>整数题目</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="174"/>
        <source>Axes such as (1, 2, 2) and (2, 3, 6), whose lengths are whole</source>
        <translation>如 (1, 2, 2) 和 (2, 3, 6) 这样长度为整数的轴</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="178"/>
        <source>New exercise</source>
        <translation>新题目</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="207"/>
        <source>Your R, row %1, column %2</source>
        <translation>你的 R，第 %1 行，第 %2 列</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="208"/>
        <source>A number, a fraction or a root; Enter checks</source>
        <translation>数字、分数或根式；按回车键检查</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="223"/>
        <source>α (degrees)</source>
        <translation>α（度）</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="223"/>
        <source>β (degrees)</source>
        <translation>β（度）</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="228"/>
        <source>Enter checks</source>
        <translation>按回车键检查</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="237"/>
        <source>Check</source>
        <translation>检查</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="240"/>
        <source>Reveal the answer</source>
        <translation>显示答案</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="242"/>
        <source>Show in the scene</source>
        <translation>在场景中显示</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="244"/>
        <source>Open this exercise as the lesson: the panels then show R</source>
        <translation>把这道题作为课件打开：各面板随即显示 R</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="269"/>
        <source>This session</source>
        <translation>本次练习</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="281"/>
        <source>Type ° into the answer field; deg does the same</source>
        <translation>在答案框中输入 °；输入 deg 效果相同</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="284"/>
        <source>Degree sign</source>
        <translation>度数符号</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="285"/>
        <source>Types ° at the cursor of the answer field last used</source>
        <translation>在最近使用的答案框的光标处输入 °</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="278"/>
        <source>types °, as in cos(30°)</source>
        <translation>输入 °，例如 cos(30°)</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="370"/>
        <source>Fractions and roots are fine: 1/3, -2/3, sqrt(3)/2, √2/2, ½; so is a decimal comma (0,5).</source>
        <translation>可以输入分数和根式：1/3、-2/3、sqrt(3)/2、√2/2、½；也可以用逗号作小数点（0,5）。</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="426"/>
        <source>&lt;b style=&apos;color:%1&apos;&gt;✓ All right.&lt;/b&gt; Try a new exercise.</source>
        <translation>&lt;b style=&apos;color:%1&apos;&gt;✓ 全部正确。&lt;/b&gt;试试新题目吧。</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="432"/>
        <source>&lt;b style=&apos;color:%1&apos;&gt;✗ %2 not right yet:&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b style=&apos;color:%1&apos;&gt;✗ 还有 %2 处不正确：&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/practice_panel.py" line="467"/>
        <source>The answer is filled in. Step through it in the Steps panel.</source>
        <translation>答案已填入。可在“步骤”面板中逐步查看。</translation>
    </message>
</context>
<context>
    <name>ProbePointRow</name>
    <message>
        <location filename="../controls/probe_row.py" line="68"/>
        <source>Point p</source>
        <extracomment>The key that starts picking p on the model, as the window&apos;s Model menu gives it.</extracomment>
        <translation>点 p</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="69"/>
        <source>The point of §1 and §4; typing one makes it the lesson&apos;s own</source>
        <translation>§1 与 §4 所用的点；输入坐标后它就成为本课自己的点</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="72"/>
        <source>Pick on the model (%1)</source>
        <translation>在模型上选取（%1）</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="75"/>
        <source>Use the orbit point</source>
        <translation>使用轨迹点</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="98"/>
        <source>p is a point of its own, drawn in the scene with its letter.</source>
        <translation>p 是单独选定的点，在场景中以字母 p 标出。</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="100"/>
        <source>p is the orbit point; type or pick another.</source>
        <translation>p 即轨迹点；可以输入或选取另一个点。</translation>
    </message>
    <message>
        <location filename="../controls/probe_row.py" line="107"/>
        <source>Not changed: %1</source>
        <translation>未更改：%1</translation>
    </message>
</context>
<context>
    <name>SceneView</name>
    <message>
        <location filename="../scene_view.py" line="86"/>
        <source>α undefined here
(c on X: 0° taken)</source>
        <extracomment>How long after a big model is set up its first frame is drawn: time for the turn in which the panels show the new model (about 20 ms with llvmpipe), which would otherwise run in the same turn as the frame, since Qt fires every due timer at once. How long after a frame of α&apos;s sweep through a jump the next is asked for: about the frame interval of a play, which the frame&apos;s own time on a slow renderer lengthens.</extracomment>
        <translation>此处 α 无定义
（c 在 X 轴上：取 0°）</translation>
    </message>
    <message>
        <location filename="../scene_view.py" line="87"/>
        <source>α = %1
(c %2 from X, where α is undefined)</source>
        <translation>α = %1
（c 离 X 轴 %2，α 在 X 轴上无定义）</translation>
    </message>
    <message>
        <location filename="../scene_view.py" line="88"/>
        <source>α jumped %1
(c near X)</source>
        <translation>α 跳变了 %1
（c 靠近 X 轴）</translation>
    </message>
</context>
<context>
    <name>StepChoice</name>
    <message>
        <location filename="../backwards_practice.py" line="242"/>
        <source>The wrong step is:</source>
        <translation>错误的一步是：</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="255"/>
        <location filename="../backwards_practice.py" line="268"/>
        <source>Step %1</source>
        <translation>第 %1 步</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="256"/>
        <source>Names this step as the wrong one</source>
        <translation>指认这一步是错误的</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="280"/>
        <source>Step %1: %2</source>
        <translation>第 %1 步：%2</translation>
    </message>
</context>
<context>
    <name>StepSwap</name>
    <message>
        <location filename="../controls/step_swap.py" line="22"/>
        <source>one of them is the identity for this axis, and commutes with any step</source>
        <extracomment>Why two steps commute here, by :data:`app.core.step_order.COMMUTING_CASES`.</extracomment>
        <translation>其中一步对这条轴是单位变换，与任何一步都可交换</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="25"/>
        <source>both are translations, which commute</source>
        <translation>两步都是平移，平移可以交换</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="26"/>
        <source>the translation runs along the turn&apos;s own axis (u lies on it), so the turn leaves it be</source>
        <translation>平移沿着这次转动自身的轴（u 在这条轴上），转动不改变它</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="30"/>
        <source>both turn about the same line through O</source>
        <translation>两步都绕过 O 的同一条直线转动</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="31"/>
        <source>both are half turns about perpendicular lines through O, which commute</source>
        <translation>两步都是绕过 O 的两条互相垂直直线的半周转动，这样的半周转动可以交换</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="42"/>
        <source>&lt;b&gt;Still the rotation&lt;/b&gt; by θ about the axis: steps %1 and %2 commute here, because %3.</source>
        <translation>&lt;b&gt;仍然是&lt;/b&gt;绕旋转轴转 θ 的旋转：第 %1 步和第 %2 步在这里可以交换，因为%3。</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="52"/>
        <source>&lt;b&gt;Not the rotation by θ about the axis&lt;/b&gt;: with step %2 acting before step %1, the steps make %3. S&lt;sub&gt;%1&lt;/sub&gt;·S&lt;sub&gt;%2&lt;/sub&gt; ≠ S&lt;sub&gt;%2&lt;/sub&gt;·S&lt;sub&gt;%1&lt;/sub&gt;: order matters.</source>
        <translation>&lt;b&gt;不再是绕旋转轴转 θ 的旋转&lt;/b&gt;：第 %2 步先于第 %1 步作用时，这些步骤得到的是%3。S&lt;sub&gt;%1&lt;/sub&gt;·S&lt;sub&gt;%2&lt;/sub&gt; ≠ S&lt;sub&gt;%2&lt;/sub&gt;·S&lt;sub&gt;%1&lt;/sub&gt;：顺序很重要。</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="70"/>
        <source>a turn about the axis, but by %1° instead of θ = %2°</source>
        <translation>绕旋转轴的转动，但转了 %1° 而不是 θ = %2°</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="78"/>
        <source>a turn by %1° about another line, through %2 along %3</source>
        <translation>绕另一条直线（经过 %2，方向 %3）转 %1°</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="87"/>
        <source>a screw: a turn by %1° about the line through %2 along %3 and a slide of %4</source>
        <translation>螺旋运动：绕经过 %2、方向 %3 的直线转 %1°，并沿它滑动 %4</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="98"/>
        <source>a translation by %1, with no turn</source>
        <translation>平移 %1，没有转动</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="102"/>
        <source>no motion at all</source>
        <translation>完全没有运动</translation>
    </message>
</context>
<context>
    <name>StepSwapView</name>
    <message>
        <location filename="../controls/step_swap.py" line="127"/>
        <source>Swapped steps give the same rotation only in special cases: a step that is the identity for this axis, two translations, a translation along a turn&apos;s own axis, turns about one line, or half turns about perpendicular lines.</source>
        <translation>交换后的步骤只有在特殊情况下才给出同一个旋转：某一步对这条轴是单位变换、两步都是平移、平移沿着转动自身的轴、绕同一条直线的转动，或绕互相垂直直线的半周转动。</translation>
    </message>
    <message>
        <location filename="../controls/step_swap.py" line="146"/>
        <source>&lt;b&gt;M′, steps %1 and %2 swapped&lt;/b&gt;: the steps act in the order %3; the entries that differ from M are shaded</source>
        <translation>&lt;b&gt;M′，第 %1 步和第 %2 步已交换&lt;/b&gt;：各步骤按 %3 的顺序作用；与 M 不同的元素已加底色</translation>
    </message>
</context>
<context>
    <name>StepsPanel</name>
    <message>
        <location filename="../widgets/steps_panel.py" line="211"/>
        <source>Back to the paper&apos;s order</source>
        <translation>恢复论文中的顺序</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="213"/>
        <source>Swap with next</source>
        <translation>与下一步交换</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="224"/>
        <source>⇅ Back to the paper&apos;s order</source>
        <translation>⇅ 恢复论文中的顺序</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="226"/>
        <source>Steps %1 and %2 are swapped: put them back</source>
        <translation>第 %1 步和第 %2 步已交换：把它们换回来</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="232"/>
        <source>⇅ Swap with next</source>
        <translation>⇅ 与下一步交换</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="236"/>
        <source>Let step %1 act after step %2, to see where the model ends up</source>
        <translation>让第 %1 步在第 %2 步之后作用，看看模型最后落在哪里</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="241"/>
        <source>Choose a step with a next one to swap it with</source>
        <translation>请选择一个后面还有下一步的步骤来交换</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="462"/>
        <source>&lt;b&gt;α is undefined at the X axis.&lt;/b&gt; Here √(c₂² + c₃²) is only %1 of |c|. α = atan(c₂ / c₃) is the direction of the tiny (c₂, c₃) about X, so it jumps as c turns towards X: 90° for c = (1, 10⁻¹², 0), 0° for (1, 0, 10⁻¹²); here α = %2°. On X itself freerot takes α = 0, and step 2 is the identity. R stays smooth: formula (3) needs only c and θ, and the 7 steps give the same M whatever α is.</source>
        <translation>&lt;b&gt;在 X 轴上 α 没有定义。&lt;/b&gt;这里 √(c₂² + c₃²) 只有 |c| 的 %1。α = atan(c₂ / c₃) 是很小的 (c₂, c₃) 绕 X 轴的方向，所以 c 转向 X 轴时 α 会跳变：c = (1, 10⁻¹², 0) 时为 90°，(1, 0, 10⁻¹²) 时为 0°；此处 α = %2°。在 X 轴上 freerot 取 α = 0，第 2 步就是单位变换。R 仍然是平滑的：公式 (3) 只用到 c 和 θ，无论 α 取什么，7 个步骤都得到同一个 M。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="288"/>
        <source>Exact values (√3/2, 1/3)</source>
        <extracomment>Why α jumps near ±X; shown only there, for the composite.</extracomment>
        <translation>精确值（√3/2、1/3）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="291"/>
        <source>Where c is whole numbers and θ a multiple of 15°, the steps and their products show their entries exactly, once a step has run</source>
        <translation>当 c 的分量为整数且 θ 为 15° 的倍数时，各步及其乘积在该步完成后以精确值显示</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="518"/>
        <source>The entries in decimals have no short exact form; the others are exact.</source>
        <translation>以小数显示的元素没有简短的精确形式；其余元素是精确的。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="481"/>
        <source>Exact values once the step has run.</source>
        <translation>该步完成后显示精确值。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="495"/>
        <source>Exact values need sympy: pip install &apos;freerot[exact]&apos;</source>
        <translation>精确值需要 sympy：pip install &apos;freerot[exact]&apos;</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="498"/>
        <source>Decimals: %1.</source>
        <translation>以小数显示：%1。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="515"/>
        <source>The entries are exact.</source>
        <translation>各元素均为精确值。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="43"/>
        <source>Composite: 7 steps (§2)</source>
        <translation>复合变换：7 步（§2）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="44"/>
        <source>Change of frame: A·Rz(θ)·Aᵀ, 5 steps (§5)</source>
        <translation>坐标系变换：A·Rz(θ)·Aᵀ，5 步（§5）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="84"/>
        <source>  — identity</source>
        <extracomment>The whole product in symbols, for the heading at step 0.</extracomment>
        <translation>  — 单位变换</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="161"/>
        <source>Derivation:</source>
        <extracomment>Presentation mode&apos;s: the current step and its matrices only. Exact steps found, by (method, point, direction, angle): sympy takes milliseconds each. The exact entries shown, or None for decimals: the folds refit when they change. Folds of 1: exact entries tight, (1+√3)/3; 2: each on two lines, (1+√3) over /3.</extracomment>
        <translation>推导方法：</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="169"/>
        <source>Derivation</source>
        <translation>推导方法</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="135"/>
        <source>Steps</source>
        <extracomment>How many lessons&apos; exact steps the panel keeps. The exact step matrices and their products, None where an entry has no short exact form.</extracomment>
        <translation>步骤</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="135"/>
        <source>Choose a step to show the scene at its end</source>
        <translation>选择一步，场景显示该步结束时的状态</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="177"/>
        <source>◀ Previous</source>
        <translation>◀ 上一步</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="178"/>
        <source>Run the step backwards (Page Up)</source>
        <translation>倒放这一步（Page Up）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="180"/>
        <source>Next ▶</source>
        <translation>下一步 ▶</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="181"/>
        <source>Run the next step (Page Down)</source>
        <translation>执行下一步（Page Down）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="183"/>
        <location filename="../widgets/steps_panel.py" line="332"/>
        <source>▶ Play through</source>
        <translation>▶ 依次播放</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="184"/>
        <source>Run every step in turn from the start (P)</source>
        <translation>从头依次执行每一步（P）</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="187"/>
        <source>Previous step</source>
        <translation>上一步</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="188"/>
        <source>Next step</source>
        <translation>下一步</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="189"/>
        <location filename="../widgets/steps_panel.py" line="334"/>
        <source>Play through the steps</source>
        <translation>依次播放各步骤</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="332"/>
        <source>■ Stop</source>
        <translation>■ 停止</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="334"/>
        <source>Stop the steps</source>
        <translation>停止逐步播放</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="355"/>
        <source>0.  The whole rotation: θ at once</source>
        <translation>0.  整体旋转：一次转过 θ</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="399"/>
        <source> — running, %1%</source>
        <translation> — 进行中，%1%</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="402"/>
        <source> — not yet run</source>
        <translation> — 尚未执行</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="403"/>
        <source>Step %1 of %2: %3</source>
        <translation>第 %1 步（共 %2 步）：%3</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="408"/>
        <source>&lt;b&gt;S&lt;sub&gt;%1&lt;/sub&gt;, this step&lt;/b&gt;</source>
        <translation>&lt;b&gt;S&lt;sub&gt;%1&lt;/sub&gt;，本步&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="420"/>
        <source>&lt;b&gt;P&lt;sub&gt;%1&lt;/sub&gt; = %2&lt;/b&gt;, where the scene stands; the entries this step changed are shaded</source>
        <translation>&lt;b&gt;P&lt;sub&gt;%1&lt;/sub&gt; = %2&lt;/b&gt;，即场景当前所处的位置；本步改变的元素以底色标出</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="434"/>
        <source>All %1 steps taken: P&lt;sub&gt;%1&lt;/sub&gt; is M, the whole rotation (max difference from formula (3): %2 ε).</source>
        <translation>%1 步全部完成：P&lt;sub&gt;%1&lt;/sub&gt; 就是整体旋转 M（与公式 (3) 的最大差：%2 ε）。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="531"/>
        <source>&lt;b&gt;The whole rotation&lt;/b&gt;: θ = %1° about the axis at once</source>
        <translation>&lt;b&gt;整体旋转&lt;/b&gt;：绕旋转轴一次转过 θ = %1°</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="538"/>
        <source>The %1 steps below build the same M one at a time. Press Next (Page Down) to run the first step, or Play through to run them all.</source>
        <translation>下面的 %1 个步骤逐一构成同一个 M。按“下一步”（Page Down）执行第一步，或按“依次播放”执行全部步骤。</translation>
    </message>
    <message>
        <location filename="../widgets/steps_panel.py" line="548"/>
        <source>&lt;b&gt;M, the whole rotation&lt;/b&gt;</source>
        <translation>&lt;b&gt;M，整体旋转&lt;/b&gt;</translation>
    </message>
</context>
<context>
    <name>SurfacePicker</name>
    <message>
        <location filename="../picking.py" line="20"/>
        <source>Click on the model to put the axis point u there (Esc cancels).</source>
        <translation>点击模型，把轴上的点 u 放在该处（Esc 取消）。</translation>
    </message>
    <message>
        <location filename="../picking.py" line="23"/>
        <source>Click on the model to choose the point whose orbit is drawn (Esc cancels).</source>
        <translation>点击模型，选取要画出其轨迹的点（Esc 取消）。</translation>
    </message>
    <message>
        <location filename="../picking.py" line="27"/>
        <source>Click on the model to choose the point p that §1 and §4 follow (Esc cancels).</source>
        <translation>点击模型，选取 §1 和 §4 所用的点 p（Esc 取消）。</translation>
    </message>
    <message>
        <location filename="../picking.py" line="31"/>
        <source>Click on the model at the first point of the axis (Esc cancels).</source>
        <translation>点击模型上旋转轴的第一个点（Esc 取消）。</translation>
    </message>
    <message>
        <location filename="../picking.py" line="35"/>
        <source>Click on the model at the second point; the axis goes from the first towards it.</source>
        <translation>点击模型上的第二个点；旋转轴从第一个点指向它。</translation>
    </message>
</context>
<context>
    <name>ThemeMenu</name>
    <message>
        <location filename="../theme.py" line="285"/>
        <source>&amp;Theme</source>
        <extracomment>The themes offered, in menu order. The least contrast between a palette&apos;s text and its window, and between its entered text and the fields&apos; base, for the palette to count as high contrast. The application&apos;s dynamic properties that keep the look the system gave it. The type size, in points, that the scene&apos;s labels and captions are drawn for.</extracomment>
        <translation>主题(&amp;T)</translation>
    </message>
    <message>
        <location filename="../theme.py" line="291"/>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location filename="../theme.py" line="292"/>
        <source>Light</source>
        <translation>浅色</translation>
    </message>
    <message>
        <location filename="../theme.py" line="293"/>
        <source>Dark</source>
        <translation>深色</translation>
    </message>
</context>
<context>
    <name>TwoPointsDialog</name>
    <message>
        <location filename="../widgets/axis_editor.py" line="74"/>
        <source>Axis through two points</source>
        <translation>经过两点的旋转轴</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="79"/>
        <source>Point p</source>
        <translation>点 p</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="80"/>
        <source>Point q</source>
        <translation>点 q</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="81"/>
        <source>From p:</source>
        <translation>起点 p：</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="82"/>
        <source>Towards q:</source>
        <translation>指向 q：</translation>
    </message>
    <message>
        <location filename="../widgets/axis_editor.py" line="94"/>
        <source>q must differ from p: they are the same point.</source>
        <translation>q 必须不同于 p：二者是同一个点。</translation>
    </message>
</context>
<context>
    <name>TwoTurns</name>
    <message>
        <location filename="../two_turns.py" line="59"/>
        <source>slide d</source>
        <extracomment>The lines of text kept for the matrix dialog&apos;s error or reading: a reading is its summary, three to five lines where the dialog is narrow, a blank line and four of u, c, θ and d. The matrix field&apos;s height in lines: a 4x4 matrix, or freerot&apos;s NumPy output in part.</extracomment>
        <translation>滑移 d</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="70"/>
        <source>slide direction</source>
        <translation>滑移方向</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="71"/>
        <source>screw axis</source>
        <translation>螺旋轴</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="104"/>
        <source>Use as the lesson&apos;s axis and angle</source>
        <translation>用作课件的旋转轴与角度</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="125"/>
        <source>A lesson is a turn about an axis: a screw&apos;s slide or a translation cannot be one.</source>
        <translation>课件是绕一条轴的旋转：螺旋运动的滑移或平移不能作为课件。</translation>
    </message>
</context>
<context>
    <name>TwoTurnsPanel</name>
    <message>
        <location filename="../two_turns.py" line="243"/>
        <source>Two turns make one</source>
        <translation>两次旋转合为一次</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="277"/>
        <source>Keep the screw after closing</source>
        <translation>关闭后保留螺旋轴</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="257"/>
        <source>First the lesson&apos;s turn, then a second one about another axis. Together they are one rigid motion, and every rigid motion is a turn about one line and a slide along it (Chasles): about parallel axes one turn, or a translation when the angles cancel; about skew axes a screw. The screw axis is drawn in the scene, and the model as the two turns leave it, in green.</source>
        <extracomment>The turn-order mistake for these two turns while the lesson shows it, else None.</extracomment>
        <translation>先做课件的旋转，再绕另一条轴做第二次旋转。两者合起来是一个刚体运动，而每个刚体运动都是绕一条直线的旋转加上沿该直线的滑移（沙勒定理）：两轴平行时合成一次旋转，角度相互抵消时则是平移；两轴异面时是螺旋运动。场景中画出螺旋轴，并以绿色显示经两次旋转后的模型。</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="302"/>
        <source>Second turn: point</source>
        <extracomment>Whether the lesson changed while nothing of the panel was shown.</extracomment>
        <translation>第二次旋转：点</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="305"/>
        <source>direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="308"/>
        <source>Second turn, point</source>
        <translation>第二次旋转，点</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="309"/>
        <source>Second turn, direction</source>
        <translation>第二次旋转，方向</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="310"/>
        <source>angle</source>
        <translation>角度</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="317"/>
        <source>Second turn, angle in degrees</source>
        <translation>第二次旋转，角度（度）</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="326"/>
        <source>M₁: the lesson&apos;s turn</source>
        <translation>M₁：课件的旋转</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="327"/>
        <source>M₂: the second turn</source>
        <translation>M₂：第二次旋转</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="273"/>
        <source>As one motion</source>
        <translation>合为一个运动</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="348"/>
        <source>Show the wrong order, M₁·M₂</source>
        <extracomment>The usual panels&apos; room between the columns and at the brackets, kept where it fits.</extracomment>
        <translation>显示错误的顺序 M₁·M₂</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="351"/>
        <source>M₁·M₂ for “first M₁, then M₂”: its pose is drawn as the mistake ghost, and chosen like any mistake, it is kept with the lesson.</source>
        <translation>把“先 M₁ 后 M₂”写成 M₁·M₂：它的姿态画作错误虚影；与其他错误一样选中后随课程保存。</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="360"/>
        <source>W = M₁·M₂, the wrong order (marked where it differs)</source>
        <translation>W = M₁·M₂，错误的顺序（不同的元素已标出）</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="393"/>
        <source>For these two turns this mistake gives the right matrix: %1</source>
        <translation>对这两次旋转，这个错误恰好给出正确的矩阵：%1</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="404"/>
        <source>%1 of the 16 entries differ: the ghost marked “mistake” in the scene is where W puts the model, beside M₂·M₁&apos;s in green.</source>
        <translation>16 个元素中有 %1 个不同：场景中标着“错误”的虚影是 W 把模型放到的位置，旁边绿色的是 M₂·M₁ 的。</translation>
    </message>
    <message>
        <location filename="../two_turns.py" line="473"/>
        <source>Second turn: %1. The last product is kept.</source>
        <translation>第二次旋转：%1。保留上一次的乘积。</translation>
    </message>
</context>
<context>
    <name>WebPage</name>
    <message>
        <location filename="../web_page.py" line="11"/>
        <source>Web page (*.html)</source>
        <translation>网页 (*.html)</translation>
    </message>
    <message>
        <location filename="../web_page.py" line="47"/>
        <source>The web page cannot be exported</source>
        <translation>无法导出网页</translation>
    </message>
</context>
<context>
    <name>freerot</name>
    <message>
        <location filename="../texts.py" line="25"/>
        <source>sin, cos and tan take radians, as in cos(pi/%1); write ° or deg for degrees, as in cos(%2°) or cos(%3deg). pi and π are both known.</source>
        <extracomment>The library&apos;s step names, explanations and errata, by their English text.</extracomment>
        <translation>sin、cos 和 tan 的参数以弧度计，例如 cos(pi/%1)；角度请加 ° 或 deg，例如 cos(%2°) 或 cos(%3deg)。pi 和 π 都可以使用。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="29"/>
        <source>No motion at all: the identity. Every point stays; any line is an axis.</source>
        <translation>完全没有运动：恒等变换。每个点都不动；任何直线都可作为轴。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="32"/>
        <source>A pure translation by %1 along (%2, %3, %4): no point stays, and there is no axis of rotation.</source>
        <translation>沿 (%2, %3, %4) 方向平移 %1 的纯平移：没有不动点，也没有旋转轴。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="36"/>
        <source>A turn by θ = %1° about the line through u = (%2, %3, %4) (its point nearest the origin) along c = (%5, %6, %7), with no slide: a rotation, as in the paper.</source>
        <translation>绕经过 u = (%2, %3, %4)（直线上离原点最近的点）、方向为 c = (%5, %6, %7) 的直线旋转 θ = %1°，没有滑移：与论文中一样，是一个旋转。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="40"/>
        <source>A turn by θ = %1° about the line through u = (%2, %3, %4) (its point nearest the origin) along c = (%5, %6, %7), and a slide of %8 along c: a screw motion.</source>
        <translation>绕经过 u = (%2, %3, %4)（直线上离原点最近的点）、方向为 c = (%5, %6, %7) 的直线旋转 θ = %1°，并沿 c 滑移 %8：一个螺旋运动。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="44"/>
        <source>Translate by −u</source>
        <translation>平移 −u</translation>
    </message>
    <message>
        <location filename="../texts.py" line="45"/>
        <source>Move the whole scene by −u = (%1, %2, %3), so that the axis point u = (%4, %5, %6) comes to the origin and the axis passes through O.</source>
        <translation>将整个场景平移 −u = (%1, %2, %3)，使轴上的点 u = (%4, %5, %6) 移到原点，旋转轴经过原点 O。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="49"/>
        <source>Rotate about X by α</source>
        <translation>绕 X 轴旋转 α</translation>
    </message>
    <message>
        <location filename="../texts.py" line="50"/>
        <source>Turn about the X axis by α = %1°, until the axis lies in the XZ plane: c becomes (%2, %3, %4).</source>
        <translation>绕 X 轴旋转 α = %1°，使旋转轴落在 XZ 平面内：c 变为 (%2, %3, %4)。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="54"/>
        <source>Rotate about Y by β</source>
        <translation>绕 Y 轴旋转 β</translation>
    </message>
    <message>
        <location filename="../texts.py" line="55"/>
        <source>Turn about the Y axis by β = %1°, until the axis lies along +Z: the rotation axis is now the Z axis.</source>
        <translation>绕 Y 轴旋转 β = %1°，使旋转轴沿 +Z 方向：此时旋转轴就是 Z 轴。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="59"/>
        <source>Rotate about Z by θ</source>
        <translation>绕 Z 轴旋转 θ</translation>
    </message>
    <message>
        <location filename="../texts.py" line="60"/>
        <source>The rotation itself: turn by θ = %1° about Z, which is now the rotation axis (§%2&apos;s plane rotation in the XY plane).</source>
        <translation>旋转本身：绕 Z 轴（此时即旋转轴）旋转 θ = %1°（即 §%2 中 XY 平面内的平面旋转）。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="64"/>
        <source>Undo the Y rotation: −β</source>
        <translation>撤销绕 Y 轴的旋转：−β</translation>
    </message>
    <message>
        <location filename="../texts.py" line="65"/>
        <source>Turn back about Y by −β = %1°; Ry(−β) = Ry(β)ᵀ.</source>
        <translation>绕 Y 轴转回 −β = %1°；Ry(−β) = Ry(β)ᵀ。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="66"/>
        <source>Undo the X rotation: −α</source>
        <translation>撤销绕 X 轴的旋转：−α</translation>
    </message>
    <message>
        <location filename="../texts.py" line="67"/>
        <source>Turn back about X by −α = %1°; the axis has its own direction c again.</source>
        <translation>绕 X 轴转回 −α = %1°；旋转轴恢复原来的方向 c。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="70"/>
        <source>Translate back by +u</source>
        <translation>平移回 +u</translation>
    </message>
    <message>
        <location filename="../texts.py" line="71"/>
        <source>Move everything back by +u = (%1, %2, %3): the axis is where it started, and the object has turned by θ about it.</source>
        <translation>将一切平移回 +u = (%1, %2, %3)：旋转轴回到原位，物体已绕它转过 θ。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="75"/>
        <source>Move the scene by −u = (%1, %2, %3), so that the frame&apos;s origin u = (%4, %5, %6) comes to O: the p − u of equation (%7).</source>
        <translation>将场景平移 −u = (%1, %2, %3)，使坐标系原点 u = (%4, %5, %6) 移到 O：即方程 (%7) 中的 p − u。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="79"/>
        <source>Into the axis frame: Aᵀ</source>
        <translation>变换到旋转轴坐标系：Aᵀ</translation>
    </message>
    <message>
        <location filename="../texts.py" line="80"/>
        <source>Apply Aᵀ, equation (%1): the frame A (a = (%2, %3, %4), b = (%5, %6, %7), c = (%8, %9, %10)) is carried onto the world axes, a onto X, b onto Y and the rotation axis c onto Z.</source>
        <translation>应用 Aᵀ，即方程 (%1)：坐标系 A（a = (%2, %3, %4)，b = (%5, %6, %7)，c = (%8, %9, %10)）变到世界坐标轴上，a 变到 X，b 变到 Y，旋转轴 c 变到 Z。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="84"/>
        <source>In the axis frame the axis is Z: turn by θ = %1° with Rz(θ).</source>
        <translation>在旋转轴坐标系中旋转轴就是 Z 轴：用 Rz(θ) 旋转 θ = %1°。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="85"/>
        <source>Back to the world: A</source>
        <translation>回到世界坐标系：A</translation>
    </message>
    <message>
        <location filename="../texts.py" line="86"/>
        <source>Apply A, equation (%1): the world axes go back onto a, b, c, and the rotation axis is along c again.</source>
        <translation>应用 A，即方程 (%1)：世界坐标轴变回 a、b、c，旋转轴再次沿 c 方向。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="90"/>
        <source>Add u = (%1, %2, %3) back, the + u of equation (%4): the point has turned by θ about the axis through u.</source>
        <translation>加回 u = (%1, %2, %3)，即方程 (%4) 中的 + u：点已绕经过 u 的旋转轴转过 θ。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="94"/>
        <source>θ = %1, so nothing turns: this step is the identity.</source>
        <translation>θ = %1，没有任何转动：这一步是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="95"/>
        <source>The rotation itself: a half turn (θ = %1°) about Z, which is now the rotation axis; every point goes to the opposite side of it.</source>
        <translation>旋转本身：绕 Z 轴（此时即旋转轴）转半圈（θ = %1°）；每个点都转到轴的另一侧。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="99"/>
        <source>In the axis frame the axis is Z: turn by θ = %1° with Rz(θ); a half turn.</source>
        <translation>在旋转轴坐标系中旋转轴就是 Z 轴：用 Rz(θ) 旋转 θ = %1°，即半圈。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="102"/>
        <source>The origin is already on the axis (u = %1), so nothing moves.</source>
        <translation>原点已在旋转轴上（u = %1），因此什么都不动。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="103"/>
        <source>The axis lies along ±X, so a turn about X cannot move it: α is undefined and this step is the identity (α = %1).</source>
        <translation>旋转轴沿 ±X 方向，绕 X 轴旋转不能改变它：α 无定义，这一步是单位变换（α = %1）。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="107"/>
        <source>Step %1 was the identity, so is its inverse.</source>
        <translation>第 %1 步是单位变换，它的逆也是。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="108"/>
        <source>u = %1, so nothing moves: the rotation is complete.</source>
        <translation>u = %1，因此什么都不动：旋转已完成。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="109"/>
        <source>The axis already lies in the XZ plane (c2 = %1), so this step is the identity.</source>
        <translation>旋转轴已在 XZ 平面内（c2 = %1），因此这一步是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="112"/>
        <source>The axis already lies along +Z (c1 = %1), so this step is the identity.</source>
        <translation>旋转轴已沿 +Z 方向（c1 = %1），因此这一步是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="115"/>
        <source>The axis is +Z, so A = I and this step is the identity.</source>
        <translation>旋转轴就是 +Z，因此 A = I，这一步是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="116"/>
        <source>A = I, so this step is the identity too.</source>
        <translation>A = I，因此这一步也是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="117"/>
        <source>After step %1 the axis already lies along +Z (c1 = %2): this step is the identity.</source>
        <translation>第 %1 步之后旋转轴已沿 +Z 方向（c1 = %2）：这一步是单位变换。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="121"/>
        <source>r23 and r32: a plus sign where a product belongs</source>
        <translation>r23 和 r32：应为乘号处印成了加号</translation>
    </message>
    <message>
        <location filename="../texts.py" line="122"/>
        <source>Every off-diagonal entry has the form ±sinθ·ck + (%1−cosθ)·ci·cj, as r21 and r31 in the paper&apos;s own working show; with + c3 the printed matrix is not orthogonal.</source>
        <translation>每个非对角元素都具有 ±sinθ·ck + (%1−cosθ)·ci·cj 的形式，论文自己推导出的 r21 和 r31 即是如此；印成 + c3 后，矩阵不再正交。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="126"/>
        <source>§%1, formula (%2)</source>
        <translation>§%1，公式 (%2)</translation>
    </message>
    <message>
        <location filename="../texts.py" line="127"/>
        <source>the product X Y Z Z⁻¹ Y⁻¹ X⁻¹ cancels to the identity</source>
        <translation>乘积 X Y Z Z⁻¹ Y⁻¹ X⁻¹ 相消为单位矩阵</translation>
    </message>
    <message>
        <location filename="../texts.py" line="128"/>
        <source>In the printed order Z·Z⁻¹, then Y·Y⁻¹ and X·X⁻¹ cancel, so it rotates nothing; the alignments Rx, Ry act first, Rz(θ) turns, and their inverses act last.</source>
        <translation>按印刷的顺序，Z·Z⁻¹、Y·Y⁻¹ 和 X·X⁻¹ 依次相消，结果什么也不旋转；正确的顺序是先作用对齐变换 Rx、Ry，再由 Rz(θ) 旋转，最后作用它们的逆。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="132"/>
        <source>§%1, the composite of §%2</source>
        <translation>§%1，§%2 中的复合变换</translation>
    </message>
    <message>
        <location filename="../texts.py" line="133"/>
        <source>the Gram–Schmidt step and the projection are garbled</source>
        <translation>格拉姆–施密特正交化一步和投影公式印错了</translation>
    </message>
    <message>
        <location filename="../texts.py" line="134"/>
        <source>Gram–Schmidt subtracts from v2 its component along v1, (v1·v2)·v1, and the projection onto the plane subtracts from v0 its component along the unit axis v3; the printed forms subtract a scaled copy of the vector itself and use v0′ before it is defined.</source>
        <translation>格拉姆–施密特正交化从 v2 中减去它沿 v1 的分量 (v1·v2)·v1，向平面的投影从 v0 中减去它沿单位轴向量 v3 的分量；印刷的公式减去的是向量自身的倍数，而且在 v0′ 定义之前就用了它。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="138"/>
        <source>§%1, step %2 and step %3</source>
        <translation>§%1，第 %2 步和第 %3 步</translation>
    </message>
    <message>
        <location filename="../texts.py" line="144"/>
        <source>Composite, %1 steps (§%2)</source>
        <extracomment>What app.core says in English: the comparison&apos;s titles and costs, the practice&apos;s exercises and score, by their English text as well.</extracomment>
        <translation>复合变换，%1 步（§%2）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="145"/>
        <source>Change of frame A·Rz·Aᵀ (§%1)</source>
        <translation>坐标系变换 A·Rz·Aᵀ（§%1）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="146"/>
        <source>Closed form, formula (%1) (§%2)</source>
        <translation>闭合形式，公式 (%1)（§%2）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="147"/>
        <source>Cylindrical, per point (§%1–§%2)</source>
        <translation>柱面坐标，逐点（§%1–§%2）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="148"/>
        <source>α, β: %1× %2+ %3√ %4÷; θ: %5 trig; six %6×%7 products: %8× %9+</source>
        <translation>α、β：%1× %2+ %3√ %4÷；θ：%5 次三角函数；六次 %6×%7 矩阵乘法：%8× %9+</translation>
    </message>
    <message>
        <location filename="../texts.py" line="149"/>
        <source>%1 steps in turn: %2× %3+</source>
        <translation>依次 %1 步：%2× %3+</translation>
    </message>
    <message>
        <location filename="../texts.py" line="150"/>
        <source>§%1: “a product of a lot of triangle rotations and translations … too many variables to calculate the intermediate … no efficiencies, the accuracy is also unknown.”</source>
        <translation>§%1：“许多三角旋转与平移的乘积……中间量要计算的变量太多……没有效率，精度也未知。”</translation>
    </message>
    <message>
        <location filename="../texts.py" line="154"/>
        <source>A: %1× %2+ %3√ %4÷; A·Rz(θ)·Aᵀ: %5× %6+ and %7 trig</source>
        <translation>A：%1× %2+ %3√ %4÷；A·Rz(θ)·Aᵀ：%5× %6+ 和 %7 次三角函数</translation>
    </message>
    <message>
        <location filename="../texts.py" line="155"/>
        <source>with M: %1× %2+</source>
        <translation>用 M：%1× %2+</translation>
    </message>
    <message>
        <location filename="../texts.py" line="156"/>
        <source>§%1–§%2: the new frame needs dot and cross products, and the paper calls the geometric route “quite time-consuming”; A&apos;s first two columns are arbitrary (§%3).</source>
        <translation>§%1–§%2：新坐标系需要点积和叉积，论文称这种几何方法“相当耗时”；A 的前两列可任意选取（§%3）。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="160"/>
        <source>formula (%1): %2× %3+ and %4 trig; t = u − R·u: %5× %6+</source>
        <translation>公式 (%1)：%2× %3+ 和 %4 次三角函数；t = u − R·u：%5× %6+</translation>
    </message>
    <message>
        <location filename="../texts.py" line="161"/>
        <source>§%1–§%2: “its parameter is only a ‘c’ vector”; “simple and easy to use”.</source>
        <translation>§%1–§%2：“它的参数只有一个向量 c”；“简单易用”。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="164"/>
        <source>no matrix: cos θ and sin θ once</source>
        <translation>不用矩阵：cos θ 和 sin θ 各算一次</translation>
    </message>
    <message>
        <location filename="../texts.py" line="165"/>
        <source>h = (p−u)·c, r = p−u−h·c, c×r, then u + h·c + cos θ·r + sin θ·c×r: %1× %2+</source>
        <translation>h = (p−u)·c，r = p−u−h·c，c×r，再求 u + h·c + cos θ·r + sin θ·c×r：%1× %2+</translation>
    </message>
    <message>
        <location filename="../texts.py" line="168"/>
        <source>§%1–§%2: each point is located by its relative displacement in the new frame, “merely a geometric algebra approach”.</source>
        <translation>§%1–§%2：每个点由它在新坐标系中的相对位移确定，“只是一种几何代数方法”。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="172"/>
        <source>Y was chosen: of the world axes it is the most nearly perpendicular to c (|c2| = %1 is the smallest component)</source>
        <translation>选取 Y：在世界坐标轴中它最接近垂直于 c（|c2| = %1 是最小的分量）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="176"/>
        <source>X was chosen: of the world axes it is the most nearly perpendicular to c (|c1| = %1 is the smallest component)</source>
        <translation>选取 X：在世界坐标轴中它最接近垂直于 c（|c1| = %1 是最小的分量）</translation>
    </message>
    <message>
        <location filename="../texts.py" line="180"/>
        <source>given</source>
        <translation>由用户给定</translation>
    </message>
    <message>
        <location filename="../texts.py" line="181"/>
        <source>Rotate by θ = %1° about the axis through the origin along (%2, %3, %4). Make c unit length, then give the nine entries of R to %5 decimals, or exactly: each is right within ±%6.</source>
        <translation>绕经过原点、方向为 (%2, %3, %4) 的轴旋转 θ = %1°。先把 c 化为单位向量，再写出 R 的九个元素，保留 %5 位小数或写出精确值：每个元素误差在 ±%6 以内即为正确。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="185"/>
        <source>For the axis through the origin along (%1, %2, %3), find the composite&apos;s angles: α, the turn about X that brings the axis into the XZ plane, and β, the turn about Y that then brings it onto +Z. Give them in degrees: each is right within ±%4°.</source>
        <translation>对经过原点、方向为 (%1, %2, %3) 的轴，求复合变换中的角：α 是绕 X 轴使旋转轴落入 XZ 平面的转角，β 是随后绕 Y 轴使它转到 +Z 的转角。以度为单位作答：每个角误差在 ±%4° 以内即为正确。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="189"/>
        <source>Did you mean %1°? sin, cos and tan read %2 as radians; type %3° or %4deg.</source>
        <translation>你是不是想写 %1°？sin、cos 和 tan 会把 %2 当作弧度；请输入 %3° 或 %4deg。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="193"/>
        <source>not exact: the direction (%1, %2, %3) is not made of whole numbers from %4 to %5</source>
        <translation>无精确值：方向 (%1, %2, %3) 不是由 %4 到 %5 之间的整数组成</translation>
    </message>
    <message>
        <location filename="../texts.py" line="197"/>
        <source>not exact: θ = %1° is not a multiple of %2°</source>
        <translation>无精确值：θ = %1° 不是 %2° 的倍数</translation>
    </message>
    <message>
        <location filename="../texts.py" line="198"/>
        <source>not exact: u has %1, not a number of at most %2 decimals within ±%3</source>
        <translation>无精确值：u 含有 %1，不是 ±%3 以内、至多 %2 位小数的数</translation>
    </message>
    <message>
        <location filename="../texts.py" line="201"/>
        <source>R and M are exact.</source>
        <translation>R 和 M 均为精确值。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="202"/>
        <source>R and M: not exact: the direction (%1, %2, %3) is not made of whole numbers from %4 to %5.</source>
        <translation>R 和 M：无精确值：方向 (%1, %2, %3) 不是由 %4 到 %5 之间的整数组成。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="206"/>
        <source>R and M: not exact: θ = %1° is not a multiple of %2°.</source>
        <translation>R 和 M：无精确值：θ = %1° 不是 %2° 的倍数。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="207"/>
        <source>R is exact. M: not exact: u has %1, not a number of at most %2 decimals within ±%3.</source>
        <translation>R 为精确值。M：无精确值：u 含有 %1，不是 ±%3 以内、至多 %2 位小数的数。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="211"/>
        <source>Score: no exercise answered yet.</source>
        <translation>得分：尚未作答。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="212"/>
        <source>Score: %1 of %2 solved, %3 at the first check.</source>
        <translation>得分：%2 题中答对 %1 题，其中 %3 题一次答对。</translation>
    </message>
    <message>
        <location filename="../texts.py" line="213"/>
        <source>Z was chosen: of the world axes it is the most nearly perpendicular to c (|c3| = %1 is the smallest component)</source>
        <translation>选取 Z：在世界坐标轴中它最接近垂直于 c（|c3| = %1 是最小的分量）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="37"/>
        <source>rotating about the origin instead of about the axis through u</source>
        <extracomment>The mistakes&apos; English texts with their numbers taken out, for the translation.</extracomment>
        <translation>绕原点旋转，而不是绕经过 u 的轴旋转</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="38"/>
        <source>Without T(−u) first and T(u) last the model turns about the parallel line through the origin. In the picture the ghost has the right attitude but stands shifted sideways, off the orbit circle around the drawn axis.</source>
        <translation>没有先做 T(−u)、最后做 T(u)，模型就绕经过原点的平行直线旋转。图中虚影的朝向正确，但整体向旁边平移，离开了绕所画轴的轨迹圆。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="42"/>
        <source>u lies on the line through the origin along c (u is %1 or parallel to c).</source>
        <translation>u 位于经过原点、沿 c 方向的直线上（u 为 %1 或与 c 平行）。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="45"/>
        <source>W = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)   (T(u) and T(−u) left out)</source>
        <translation>W = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)   （漏掉了 T(u) 和 T(−u)）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="46"/>
        <source>T and T⁻¹ swapped</source>
        <translation>T 与 T⁻¹ 互换</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="47"/>
        <source>Moving by +u first carries the axis to %1u instead of to the origin, so the turn is about the parallel line through −u. The ghost has the right attitude but is shifted twice as far as in the origin mistake, to the other side of the origin.</source>
        <translation>先平移 +u 会把轴移到 %1u 而不是原点，于是旋转是绕经过 −u 的平行直线进行的。虚影的朝向正确，但平移距离是“绕原点”错误的两倍，并且在原点的另一侧。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="51"/>
        <source>W = T(−u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(u)</source>
        <translation>W = T(−u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(u)</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="52"/>
        <source>the inverse rotation (Rᵀ, or θ&apos;s sign flipped)</source>
        <translation>逆旋转（用了 Rᵀ，或 θ 的符号反了）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="53"/>
        <source>Rz(−θ), or R transposed, turns the other way round the same axis: by the left-hand rule instead of the right-hand rule. The ghost lies on the orbit circle, as far from the start as the model but on the other side.</source>
        <translation>Rz(−θ) 或 R 的转置绕同一条轴朝相反方向旋转：按左手定则而不是右手定则。虚影位于轨迹圆上，离起始位置与模型一样远，但在另一侧。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="57"/>
        <source>θ is %1° or a half turn (±%2°), where a turn and its inverse agree.</source>
        <translation>θ 为 %1° 或半圈（±%2°），此时旋转与其逆相同。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="60"/>
        <source>W = T(u)·Rx(−α)·Ry(−β)·Rz(−θ)·Ry(β)·Rx(α)·T(−u) = M⁻¹</source>
        <translation>W = T(u)·Rx(−α)·Ry(−β)·Rz(−θ)·Ry(β)·Rx(α)·T(−u) = M⁻¹</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="61"/>
        <source>the sine signs in R_y flipped</source>
        <translation>R_y 中正弦项的符号写反</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="62"/>
        <source>R_y is the one elementary rotation with +sin above the diagonal; written like R_x and R_z it turns the other way, so Ry does not bring c onto Z and the turn is about another line. The ghost is turned about an axis tilted away from the drawn one.</source>
        <translation>R_y 是唯一一个对角线上方为 +sin 的基本旋转；若照 R_x 和 R_z 的样子写，它就朝相反方向转，Ry 不能把 c 转到 Z 上，旋转便绕另一条直线进行。虚影绕一条偏离所画轴的倾斜轴旋转。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="66"/>
        <source>β is %1 (c1 = %2: c already lies in the YZ plane), so that R_y is the identity.</source>
        <translation>β 为 %1（c1 = %2：c 已在 YZ 平面内），因此 R_y 是单位矩阵。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="69"/>
        <source>W = T(u)·Rx(−α)·Ry(β)·Rz(θ)·Ry(−β)·Rx(α)·T(−u)   (Ry written as Ry(−β))</source>
        <translation>W = T(u)·Rx(−α)·Ry(β)·Rz(θ)·Ry(−β)·Rx(α)·T(−u)   （把 Ry 写成了 Ry(−β)）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="72"/>
        <source>degrees passed where radians are meant</source>
        <translation>该用弧度的地方用了角度</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="73"/>
        <source>cos and sin take radians: %1 read as radians is about %2°, i.e. %3° after whole turns. The ghost turns about the right axis but by an angle that looks unrelated to θ, often far round the orbit circle.</source>
        <translation>cos 和 sin 接受的是弧度：%1 当作弧度约为 %2°，去掉整圈后为 %3°。虚影绕正确的轴旋转，但转过的角度看上去与 θ 毫无关系，常常沿轨迹圆转出很远。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="77"/>
        <source>θ in degrees, read as radians, is the same turn (as for θ = %1).</source>
        <translation>以度为单位的 θ 当作弧度读时恰好是同一个旋转（例如 θ = %1）。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="80"/>
        <source>W = T(u)·Rx(−α)·Ry(−β)·Rz(θ° read as radians)·Ry(β)·Rx(α)·T(−u)</source>
        <translation>W = T(u)·Rx(−α)·Ry(−β)·Rz(把 θ° 当作弧度)·Ry(β)·Rx(α)·T(−u)</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="81"/>
        <source>c not made a unit vector before formula (%1)</source>
        <translation>使用公式 (%1) 前没有把 c 化为单位向量</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="82"/>
        <source>Formula (%1) holds only for |c| = %2; with a longer c the matrix stretches along the axis and is not a rotation. The ghost is scaled, larger or smaller than the model, and no longer a rigid copy of it.</source>
        <translation>公式 (%1) 只在 |c| = %2 时成立；c 更长时矩阵会沿轴方向拉伸，不再是旋转。虚影被缩放，比模型大或小，不再是模型的刚体副本。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="86"/>
        <source>the typed c already has length %1 (or θ is %2).</source>
        <translation>输入的 c 长度已经是 %1（或 θ 为 %2）。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="87"/>
        <source>W = T(u)·((%1−cosθ)·c·cᵀ + cosθ·I + sinθ·[c]ₓ)·T(−u) with the typed, non-unit c</source>
        <translation>W = T(u)·((%1−cosθ)·c·cᵀ + cosθ·I + sinθ·[c]ₓ)·T(−u)，其中 c 为输入的非单位向量</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="90"/>
        <source>α and β undone in the wrong order (Rx⁻¹ before Ry⁻¹)</source>
        <translation>撤销 α 和 β 的顺序错误（先 Rx⁻¹ 后 Ry⁻¹）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="91"/>
        <source>The alignments must be undone last-in first-out: Ry⁻¹ then Rx⁻¹. In the other order the model is not brought back to the axis&apos;s own frame, so the ghost is turned and tipped away from both the start and the right pose.</source>
        <translation>对齐旋转必须按后进先出的顺序撤销：先 Ry⁻¹，再 Rx⁻¹。顺序反了，模型就回不到轴自身的坐标系，虚影既偏离起始姿态，也偏离正确姿态。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="95"/>
        <source>α or β is %1, so that the two undoing turns commute.</source>
        <translation>α 或 β 为 %1，因此两个撤销旋转可以交换。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="96"/>
        <source>W = T(u)·Ry(−β)·Rx(−α)·Rz(θ)·Ry(β)·Rx(α)·T(−u)</source>
        <translation>W = T(u)·Ry(−β)·Rx(−α)·Rz(θ)·Ry(β)·Rx(α)·T(−u)</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="97"/>
        <source>two turns composed in the wrong order (M₁·M₂ for “first M₁, then M₂”)</source>
        <translation>两次旋转的复合顺序错误（“先 M₁ 后 M₂”写成了 M₁·M₂）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="100"/>
        <source>With column vectors the matrix nearest the point acts first, so M₁·M₂ does the second turn first. Turns about different axes do not commute: the ghost ends in another pose than the model after both turns.</source>
        <translation>使用列向量时，离点最近的矩阵最先作用，所以 M₁·M₂ 先做的是第二次旋转。绕不同轴的旋转不可交换：虚影最终的姿态与两次旋转后的模型不同。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="104"/>
        <source>the two turns commute (the same axis line, or either angle %1).</source>
        <translation>两次旋转可以交换（同一条轴线，或任一角度为 %1）。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="105"/>
        <source>W = M₁·M₂ instead of M₂·M₁   (column vectors: the first turn stands rightmost)</source>
        <translation>W = M₁·M₂ 而不是 M₂·M₁   （列向量：第一次旋转写在最右边）</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="108"/>
        <source>the two turns commute: one of them is by %1° (or whole turns) and leaves every point where it is.</source>
        <translation>两次旋转可交换：其中一次转 %1°（或整圈），每个点都留在原处。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="112"/>
        <source>the two turns commute: they are about the same line, and turns about one line add up in either order.</source>
        <translation>两次旋转可交换：它们绕同一条直线，绕同一直线的旋转无论先后都相加。</translation>
    </message>
    <message>
        <location filename="../widgets/mistake_panel.py" line="116"/>
        <source>the two turns commute: both are half turns (%1°) about lines that meet at right angles, and each carries the other&apos;s line onto itself.</source>
        <translation>两次旋转可交换：两者都是绕垂直相交直线的半圈（%1°），每一次都把另一次的轴线映到自身。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="66"/>
        <source>You turned about the origin, not about the axis through u = (%1, %2, %3): the attitude is right, the position is not.</source>
        <extracomment>The core&apos;s sentences with their numbers taken out, for the translation (:func:`app.qt.i18n.library_text` puts the numbers back).</extracomment>
        <translation>你绕原点转动了，而不是绕过 u = (%1, %2, %3) 的轴：朝向对了，位置不对。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="71"/>
        <source>You turned about another line: the axis is parallel to yours but passes through u = (%1, %2, %3).</source>
        <translation>你绕另一条直线转动了：正确的轴与你的轴平行，但经过 u = (%1, %2, %3)。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="76"/>
        <source>You turned the other way round the axis: the inverse rotation (Rᵀ, or θ&apos;s sign flipped). Flip the sign of θ, or of c.</source>
        <translation>你绕轴转反了方向：这是逆转动（Rᵀ，或 θ 的符号反了）。把 θ 或 c 的符号反过来。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="81"/>
        <source>That is no turn at all: θ is %1 (or a whole number of turns). Set θ too.</source>
        <translation>这根本没有转动：θ 为 %1（或整数圈）。也要设置 θ。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="84"/>
        <source>That does not reach the end pose: your angle is %1° off and your direction %2° off.</source>
        <translation>这没有到达终止姿态：你的角度差 %1°，方向差 %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="88"/>
        <source>Step %1 is right: it is T(−u), the translation by −u = (%2, %3, %4).</source>
        <translation>第 %1 步是对的：它是 T(−u)，平移 −u = (%2, %3, %4)。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="91"/>
        <source>Step %1 is right: it is Rx(α) with α = %2°.</source>
        <translation>第 %1 步是对的：它是 Rx(α)，α = %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="92"/>
        <source>Step %1 is right: it is Ry(β) with β = %2°.</source>
        <translation>第 %1 步是对的：它是 Ry(β)，β = %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="93"/>
        <source>Step %1 is right: it is Rz(θ) with θ = %2°.</source>
        <translation>第 %1 步是对的：它是 Rz(θ)，θ = %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="94"/>
        <source>Step %1 is right: it is Ry(−β) with β = %2°.</source>
        <translation>第 %1 步是对的：它是 Ry(−β)，β = %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="95"/>
        <source>Step %1 is right: it is Rx(−α) with α = %2°.</source>
        <translation>第 %1 步是对的：它是 Rx(−α)，α = %2°。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="96"/>
        <source>Step %1 is right: it is T(u), the translation by u = (%2, %3, %4).</source>
        <translation>第 %1 步是对的：它是 T(u)，平移 u = (%2, %3, %4)。</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="99"/>
        <source>T in place of T⁻¹ (or the reverse): the sign of u flipped</source>
        <translation>用 T 代替了 T⁻¹（或反之）：u 的符号反了</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="100"/>
        <source>its angle&apos;s sign flipped</source>
        <translation>它的角度符号反了</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="101"/>
        <source>the sign of its sine terms flipped, the classic slip in R_y</source>
        <translation>它的正弦项符号反了，这是 R_y 中的经典失误</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="102"/>
        <source>its neighbour&apos;s matrix in its place: Rx and Ry taken in the wrong order</source>
        <translation>它的位置上放了相邻一步的矩阵：Rx 与 Ry 的顺序弄错了</translation>
    </message>
    <message>
        <location filename="../backwards_practice.py" line="105"/>
        <source>θ in degrees read as radians</source>
        <translation>以度为单位的 θ 被当作弧度读取</translation>
    </message>
</context>
</TS>
