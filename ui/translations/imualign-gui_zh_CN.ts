<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>InputText</name>
    <message>
        <source>%1 (for the engineer: %2)</source>
        <translation>%1（供工程师参考：%2）</translation>
    </message>
    <message>
        <source>Refused: this is not a serial number (it holds a control character or is longer than 256 characters). Scan the unit&apos;s label again.</source>
        <translation>已拒绝：这不是序列号（含有控制字符或超过 256 个字符）。请重新扫描被测件的标签。</translation>
    </message>
    <message>
        <source>Refused: not a serial number of the units this station calibrates. Check the label, then scan again.</source>
        <translation>已拒绝：不是本测试台所校准产品的序列号。请检查标签后重新扫描。</translation>
    </message>
    <message>
        <source>Refused: this serial number is already in slot %1.</source>
        <translation>已拒绝：该序列号已在槽位 %1 中。</translation>
    </message>
    <message>
        <source>Slot %1: %2</source>
        <translation>槽位 %1：%2</translation>
    </message>
    <message>
        <source>%1 serial numbers, but the fixture has %2 slots: clear the extra ones.</source>
        <translation>%1 个序列号，但工装只有 %2 个槽位：请清除多余的序列号。</translation>
    </message>
    <message>
        <source>The run profile cannot be used on this station. Call the engineer.</source>
        <translation>该测试配置无法在本测试台上使用。请联系工程师。</translation>
    </message>
    <message>
        <source>The station&apos;s settings cannot be used. Call the engineer.</source>
        <translation>测试台的设置无法使用。请联系工程师。</translation>
    </message>
    <message>
        <source>The run cannot start. Call the engineer.</source>
        <translation>无法开始测试。请联系工程师。</translation>
    </message>
    <message>
        <source>Slot %1: the unit&apos;s port did not open. Check the cable of slot %1, then press START again.</source>
        <translation>槽位 %1：被测件的端口未能打开。请检查槽位 %1 的线缆，然后再次按“开始”。</translation>
    </message>
    <message>
        <source>The simulated station did not start. Call the engineer.</source>
        <translation>仿真测试台未能启动。请联系工程师。</translation>
    </message>
    <message>
        <source>The folder for the results cannot be created. Call the engineer.</source>
        <translation>无法创建存放结果的文件夹。请联系工程师。</translation>
    </message>
    <message>
        <source>This station needs an operator to answer its prompts. Call the engineer.</source>
        <translation>本测试台需要操作员响应其提示。请联系工程师。</translation>
    </message>
    <message>
        <source>The station cannot start the run. Call the engineer.</source>
        <translation>测试台无法开始测试。请联系工程师。</translation>
    </message>
</context>
<context>
    <name>OperatorText</name>
    <message>
        <source>Run not started: the station could not start</source>
        <translation>测试未开始：测试台无法启动</translation>
    </message>
    <message>
        <source>Run passed</source>
        <translation>测试通过</translation>
    </message>
    <message>
        <source>Run failed</source>
        <translation>测试未通过</translation>
    </message>
    <message>
        <source>Run aborted by the operator</source>
        <translation>测试已被操作员中止</translation>
    </message>
    <message>
        <source>Run stopped: emergency stop</source>
        <translation>测试已停止：急停</translation>
    </message>
    <message>
        <source>Run stopped: the door was opened</source>
        <translation>测试已停止：安全门被打开</translation>
    </message>
    <message>
        <source>Run stopped: the rate table stopped answering</source>
        <translation>测试已停止：转台不再响应</translation>
    </message>
    <message>
        <source>Run stopped: the results could not be stored</source>
        <translation>测试已停止：结果无法保存</translation>
    </message>
    <message>
        <source>Run stopped by a station fault</source>
        <translation>测试因测试台故障而停止</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <source>DOOR OPEN</source>
        <translation>安全门已打开</translation>
    </message>
    <message>
        <source>RUN ABORTED</source>
        <translation>测试已中止</translation>
    </message>
    <message>
        <source>EVERY UNIT FAILED</source>
        <translation>所有被测件均失败</translation>
    </message>
    <message>
        <source>STATION FAULT</source>
        <translation>测试台故障</translation>
    </message>
    <message>
        <source>The run&apos;s setup does not fit this station: call the engineer.</source>
        <translation>本次测试的设置与本测试台不符：请联系工程师。</translation>
    </message>
    <message>
        <source>The rate table does not answer: call the engineer.</source>
        <translation>转台无响应：请联系工程师。</translation>
    </message>
    <message>
        <source>The rate table reported a drive fault: call the engineer.</source>
        <translation>转台报告驱动故障：请联系工程师。</translation>
    </message>
    <message>
        <source>The emergency stop was pressed. Release it when it is safe.</source>
        <translation>急停按钮已被按下。确认安全后再将其复位。</translation>
    </message>
    <message>
        <source>The door was opened. Close it before the next run.</source>
        <translation>安全门被打开。下一次测试前请关好。</translation>
    </message>
    <message>
        <source>The table&apos;s watchdog stopped it: call the engineer.</source>
        <translation>转台的看门狗使其停止：请联系工程师。</translation>
    </message>
    <message>
        <source>The table did not settle: call the engineer.</source>
        <translation>转台未能稳定：请联系工程师。</translation>
    </message>
    <message>
        <source>A unit&apos;s cable or port failed: check the cables.</source>
        <translation>某个被测件的线缆或端口故障：请检查线缆。</translation>
    </message>
    <message>
        <source>Aborted by the operator.</source>
        <translation>已被操作员中止。</translation>
    </message>
    <message>
        <source>Every unit on the fixture failed during the run.</source>
        <translation>工装上的所有被测件在测试中均失败。</translation>
    </message>
    <message>
        <source>The results could not be stored: call the engineer.</source>
        <translation>结果无法保存：请联系工程师。</translation>
    </message>
    <message>
        <source>An internal error stopped the run: call the engineer.</source>
        <translation>内部错误导致测试停止：请联系工程师。</translation>
    </message>
    <message>
        <source>The run stopped: call the engineer.</source>
        <translation>测试已停止：请联系工程师。</translation>
    </message>
    <message>
        <source>Too many frames lost: %1 % (at most %2 %). Check the unit&apos;s cable.</source>
        <translation>丢失的数据帧过多：%1&#xa0;%（最多 %2&#xa0;%）。请检查被测件的线缆。</translation>
    </message>
    <message>
        <source>Misalignment φ%1 %2° is beyond ±%3°.</source>
        <translation>失准角 φ%1 %2° 超出 ±%3°。</translation>
    </message>
    <message>
        <source>Scale error of gyro %1: %2 ppm is beyond ±%3 ppm.</source>
        <translation>陀螺 %1 的标度因数误差：%2 ppm 超出 ±%3 ppm。</translation>
    </message>
    <message>
        <source>The measurement is too uncertain (±%1°, at most %2°): keep the station still and test again.</source>
        <translation>测量不确定度过大（±%1°，最多 %2°）：请保持测试台静止后重新测试。</translation>
    </message>
    <message>
        <source>Verification: %1° left after correction, more than %2°.</source>
        <translation>验证：校正后仍剩余 %1°，超过 %2°。</translation>
    </message>
    <message>
        <source>Verification: scale error %1 ppm left after correction, beyond ±%2 ppm.</source>
        <translation>验证：校正后仍剩余 %1 ppm 的标度因数误差，超出 ±%2 ppm。</translation>
    </message>
    <message>
        <source>Check %1: %2 %3 is beyond %4 %3.</source>
        <translation>检查项 %1：%2 %3 超出 %4 %3。</translation>
    </message>
    <message>
        <source>Not tested: the station could not start.</source>
        <translation>未测试：测试台无法启动。</translation>
    </message>
    <message>
        <source>Not judged: the run ended first. %1</source>
        <translation>未判定：测试提前结束。%1</translation>
    </message>
    <message>
        <source>Not judged: the run ended before the results.</source>
        <translation>未判定：测试在得出结果前结束。</translation>
    </message>
    <message>
        <source>All limits met</source>
        <translation>所有限值均满足</translation>
    </message>
    <message>
        <source>Failed during the run: %1</source>
        <translation>测试中失败：%1</translation>
    </message>
    <message>
        <source>The unit did not turn as the steps expect (M ill-conditioned, condition %1): check that the fixture was remounted at every prompt, then test again.</source>
        <translation>被测件的转动与各步骤的预期不符（M 病态，条件数 %1）：请确认每次提示时都已重新安装工装，然后重新测试。</translation>
    </message>
    <message>
        <source>infinite</source>
        <translation>无穷大</translation>
    </message>
    <message>
        <source>No alignment matrix could be computed: call the engineer.</source>
        <translation>无法计算对准矩阵：请联系工程师。</translation>
    </message>
    <message numerus="yes">
        <source>Not every step was measured (%n of %1 missing): test again.</source>
        <translation>
            <numerusform>并非每个步骤都已测量（%1 个中缺少 %n 个）：请重新测试。</numerusform>
        </translation>
    </message>
    <message>
        <source>Not every step was measured (no measurement at rest): test again.</source>
        <translation>并非每个步骤都已测量（没有静态测量）：请重新测试。</translation>
    </message>
    <message>
        <source>The unit&apos;s port vanished during the run: check its cable and plug.</source>
        <translation>测试中被测件的端口消失：请检查线缆和插头。</translation>
    </message>
    <message>
        <source>The unit&apos;s port closed during the run: check its cable and plug.</source>
        <translation>测试中被测件的端口被关闭：请检查线缆和插头。</translation>
    </message>
    <message>
        <source>The unit sent no data for %1 s: check its cable.</source>
        <translation>被测件 %1 秒内没有发送数据：请检查其线缆。</translation>
    </message>
    <message>
        <source>The unit sent no data after step %1: check its cable.</source>
        <translation>第 %1 步之后被测件没有再发送数据：请检查其线缆。</translation>
    </message>
    <message>
        <source>Gyro %1 is too noisy: %2 °/s at %3 s, the limit is %4 °/s at %5 °/s. Put the unit in the reject bin.</source>
        <translation>陀螺 %1 噪声过大：在 %3 s 处为 %2 °/s，而在 %5 °/s 下的限值为 %4 °/s。请将该被测件放入不合格品箱。</translation>
    </message>
    <message>
        <source>Put %1 in the reject bin</source>
        <translation>请将 %1 放入不合格品箱</translation>
    </message>
    <message numerus="yes">
        <source>Put the %n FAIL units in the reject bin (slots %1)</source>
        <translation>
            <numerusform>请将 %n 个不合格被测件放入不合格品箱（槽位 %1）</numerusform>
        </translation>
    </message>
    <message>
        <source>Scan the serial, then START</source>
        <translation>扫描序列号，然后按“开始”</translation>
    </message>
    <message numerus="yes">
        <source>Scan %n serials, then START</source>
        <translation>
            <numerusform>扫描 %n 个序列号，然后按“开始”</numerusform>
        </translation>
    </message>
    <message>
        <source>Scan the next serial (slot %1), or START to test 1 unit</source>
        <translation>扫描下一个序列号（槽位 %1），或按“开始”测试 1 个被测件</translation>
    </message>
    <message numerus="yes">
        <source>Scan the next serial (slot %1), or START to test %n units</source>
        <translation>
            <numerusform>扫描下一个序列号（槽位 %1），或按“开始”测试 %n 个被测件</numerusform>
        </translation>
    </message>
    <message>
        <source>Press START (or Enter) to test the unit</source>
        <translation>按“开始”（或回车键）测试该被测件</translation>
    </message>
    <message numerus="yes">
        <source>Press START (or Enter) to test %n units</source>
        <translation>
            <numerusform>按“开始”（或回车键）测试 %n 个被测件</numerusform>
        </translation>
    </message>
    <message>
        <source>Hands off – starting: checking the table and the units</source>
        <translation>请勿触碰 – 正在启动：检查转台和被测件</translation>
    </message>
    <message>
        <source>Hands off – measuring at rest</source>
        <translation>请勿触碰 – 正在静态测量</translation>
    </message>
    <message>
        <source>Hands off – table coming to rest</source>
        <translation>请勿触碰 – 转台正在停稳</translation>
    </message>
    <message>
        <source>Computing the results – hands off</source>
        <translation>正在计算结果 – 请勿触碰</translation>
    </message>
    <message>
        <source>Hands off – stopping the table</source>
        <translation>请勿触碰 – 正在停止转台</translation>
    </message>
    <message>
        <source>Hands off – table turning</source>
        <translation>请勿触碰 – 转台正在旋转</translation>
    </message>
    <message>
        <source> – %L1 s</source>
        <translation> – %L1 秒</translation>
    </message>
    <message>
        <source>Test %1 again</source>
        <translation>重新测试 %1</translation>
    </message>
    <message numerus="yes">
        <source>Test the %n units again</source>
        <translation>
            <numerusform>重新测试这 %n 个被测件</numerusform>
        </translation>
    </message>
    <message>
        <source>Passed – unload the fixture</source>
        <translation>合格 – 请卸下工装</translation>
    </message>
    <message numerus="yes">
        <source>All %n passed – unload the fixture</source>
        <translation>
            <numerusform>全部 %n 个合格 – 请卸下工装</numerusform>
        </translation>
    </message>
    <message>
        <source>  The table is stopped.</source>
        <translation>  转台已停止。</translation>
    </message>
    <message>
        <source>Mount the fixture with %1 along the table axis (pointing up), then press Continue</source>
        <translation>安装工装，使 %1 沿转台轴线（朝上），然后按“继续”</translation>
    </message>
    <message>
        <source>Ready</source>
        <translation>就绪</translation>
    </message>
    <message>
        <source>Connecting</source>
        <translation>正在连接</translation>
    </message>
    <message>
        <source>Checking the table and units</source>
        <translation>正在检查转台和被测件</translation>
    </message>
    <message>
        <source>Measuring at rest</source>
        <translation>正在静态测量</translation>
    </message>
    <message>
        <source>Table to rest, mount prompt</source>
        <translation>转台停稳，安装提示</translation>
    </message>
    <message>
        <source>Table turning</source>
        <translation>转台正在旋转</translation>
    </message>
    <message>
        <source>Computing the results</source>
        <translation>正在计算结果</translation>
    </message>
    <message>
        <source>Storing the results</source>
        <translation>正在保存结果</translation>
    </message>
    <message>
        <source>Stopping the table</source>
        <translation>正在停止转台</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>Stopped by a fault</source>
        <translation>因故障停止</translation>
    </message>
    <message>
        <source>The gyro saturated (1 sample beyond its range).</source>
        <translation>陀螺饱和（1 个采样超出量程）。</translation>
    </message>
    <message numerus="yes">
        <source>The gyro saturated (%n samples beyond its range).</source>
        <translation>
            <numerusform>陀螺饱和（%n 个采样超出量程）。</numerusform>
        </translation>
    </message>
    <message>
        <source>The station lost 1 sample of this unit (it read too slowly): test again.</source>
        <translation>测试台丢失了该被测件的 1 个采样（读取过慢）：请重新测试。</translation>
    </message>
    <message numerus="yes">
        <source>The station lost %n samples of this unit (it read too slowly): test again.</source>
        <translation>
            <numerusform>测试台丢失了该被测件的 %n 个采样（读取过慢）：请重新测试。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Too little data at rest (%n samples): check the unit&apos;s cable, then test again.</source>
        <translation>
            <numerusform>静态数据过少（%n 个采样）：请检查被测件的线缆，然后重新测试。</numerusform>
        </translation>
    </message>
    <message>
        <source>Hands off – table positioning the fixture</source>
        <translation>请勿触碰 – 转台正在定位工装</translation>
    </message>
    <message>
        <source>The outer axis turns the fixture about %1, the inner axis held at %2°</source>
        <translation>外轴使工装绕 %1 旋转，内轴保持在 %2°</translation>
    </message>
    <message>
        <source>The inner axis turns the fixture about %1, the outer axis held at %2°</source>
        <translation>内轴使工装绕 %1 旋转，外轴保持在 %2°</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>绕 %1</translation>
    </message>
    <message>
        <source>outer axis</source>
        <translation>外轴</translation>
    </message>
    <message>
        <source>outer axis %1°</source>
        <translation>外轴 %1°</translation>
    </message>
    <message>
        <source>inner axis</source>
        <translation>内轴</translation>
    </message>
    <message>
        <source>inner axis %1°</source>
        <translation>内轴 %1°</translation>
    </message>
    <message>
        <source>Positioning the table</source>
        <translation>转台正在定位</translation>
    </message>
    <message>
        <source>The units did not settle at the chamber&apos;s temperature in time: call the engineer.</source>
        <translation>被测单元未能按时稳定在温箱温度：请联系工程师。</translation>
    </message>
    <message>
        <source>The temperature chamber raised an alarm or its door was opened: call the engineer.</source>
        <translation>温箱报警或箱门被打开：请联系工程师。</translation>
    </message>
    <message>
        <source>The temperature chamber does not answer: call the engineer.</source>
        <translation>温箱无响应：请联系工程师。</translation>
    </message>
    <message>
        <source>Hands off – the chamber is bringing the units to temperature</source>
        <translation>请勿触碰 – 温箱正在使被测单元达到目标温度</translation>
    </message>
    <message>
        <source>no unit reading yet</source>
        <translation>尚无单元读数</translation>
    </message>
    <message>
        <source>units %1 to %2 °C</source>
        <translation>单元 %1 至 %2 °C</translation>
    </message>
    <message>
        <source>Soak %1 of %2 at %3 °C: chamber %4 °C, %5; stable %6 of %7 s; %8 to the timeout</source>
        <translation>恒温 %1/%2，%3 °C：温箱 %4 °C，%5；已稳定 %6/%7 s；距超时 %8</translation>
    </message>
    <message>
        <source>Chamber soaking</source>
        <translation>温箱恒温中</translation>
    </message>
</context>
<context>
    <name>OutboxMonitor</name>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 分钟</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 小时 %2 分钟</translation>
    </message>
    <message>
        <source>%1 d %2 h</source>
        <translation>%1 天 %2 小时</translation>
    </message>
    <message>
        <source>all runs sent to the central database</source>
        <translation>所有测试均已发送到中央数据库</translation>
    </message>
    <message>
        <source>1 run waiting</source>
        <translation>1 次测试等待发送</translation>
    </message>
    <message numerus="yes">
        <source>%n runs waiting</source>
        <translation>
            <numerusform>%n 次测试等待发送</numerusform>
        </translation>
    </message>
    <message>
        <source>%1, oldest %2</source>
        <translation>%1，最早的已等待 %2</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>built-in profile “%1”</source>
        <translation>内置测试配置“%1”</translation>
    </message>
    <message>
        <source>Signed in</source>
        <translation>已登录</translation>
    </message>
    <message>
        <source>Sign-in refused</source>
        <translation>登录被拒绝</translation>
    </message>
    <message>
        <source>Signed out</source>
        <translation>已退出登录</translation>
    </message>
    <message>
        <source>User added</source>
        <translation>已添加用户</translation>
    </message>
    <message>
        <source>Password changed</source>
        <translation>已更改密码</translation>
    </message>
    <message>
        <source>Device settings</source>
        <translation>设备设置</translation>
    </message>
    <message>
        <source>Profile for runs</source>
        <translation>测试所用配置</translation>
    </message>
</context>
<context>
    <name>StepText</name>
    <message>
        <source>Static capture</source>
        <translation>静态采集</translation>
    </message>
    <message>
        <source>Calibrate about %1 at %2 °/s</source>
        <translation>绕 %1 以 %2 °/s 标定</translation>
    </message>
    <message>
        <source>Verify about %1 at %2 °/s</source>
        <translation>绕 %1 以 %2 °/s 验证</translation>
    </message>
</context>
<context>
    <name>imualign::ui::AllanPlot</name>
    <message>
        <source>No static capture yet</source>
        <translation>尚无静态采集</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>陀螺 %1</translation>
    </message>
    <message>
        <source>ARW %1 deg/√h
BI %2 deg/h</source>
        <translation>ARW %1 °/√h
BI %2 °/h</translation>
    </message>
    <message>
        <source>averaging time τ (s)</source>
        <translation>平均时间 τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation (deg/s)</source>
        <translation>阿伦偏差 (°/s)</translation>
    </message>
    <message>
        <source>fitted terms: ARW, bias instability, RRW</source>
        <translation>拟合项：ARW、零偏不稳定性、RRW</translation>
    </message>
    <message>
        <source>fitted model (sum)</source>
        <translation>拟合模型（总和）</translation>
    </message>
    <message>
        <source>averaging time</source>
        <translation>平均时间</translation>
    </message>
    <message>
        <source>noise limit</source>
        <translation>噪声限值</translation>
    </message>
    <message>
        <source>bars: 68.3 % confidence interval</source>
        <translation>误差条：68.3 % 置信区间</translation>
    </message>
</context>
<context>
    <name>imualign::ui::AuditPage</name>
    <message>
        <source>Audit log</source>
        <translation>审计日志</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>操作人</translation>
    </message>
    <message>
        <source>What</source>
        <translation>内容</translation>
    </message>
    <message>
        <source>Sign in as an engineer to read the audit log.</source>
        <translation>请以工程师身份登录以查看审计日志。</translation>
    </message>
    <message numerus="yes">
        <source>The newest %n event(s) of %1, newest first. Station-level events are also sent to the line&apos;s central database.</source>
        <translation>
            <numerusform>%1 的最新 %n 条事件，最新的在前。测试台级事件也会发送到产线的中央数据库。</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot read the audit log: %1</source>
        <translation>无法读取审计日志：%1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::BudgetForm</name>
    <message>
        <source>No result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>%1 deg</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Misalignment budget</source>
        <translation>失准角误差预算</translation>
    </message>
    <message>
        <source>Article eq. 1-4, Example 1: an ADIS16485 on 6 mm × 6 mm ledges, 2 mm screws through 2.85 mm holes, 0.2 mm ledge height tolerance.</source>
        <translation>文章公式 1–4，示例 1：ADIS16485 安装在 6 mm × 6 mm 的凸台上，2 mm 螺钉穿过 2.85 mm 的孔，凸台高度公差 0.2 mm。</translation>
    </message>
    <message>
        <source>Load Example 1</source>
        <translation>载入示例 1</translation>
    </message>
    <message>
        <source>Mounting</source>
        <translation>安装</translation>
    </message>
    <message>
        <source>IMU misalignment Ψ_IMU</source>
        <translation>IMU 失准角 Ψ_IMU</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Ledge height variation H2 − H1</source>
        <translation>凸台高度差 H2 − H1</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>Package width W</source>
        <translation>封装宽度 W</translation>
    </message>
    <message>
        <source>Package length L</source>
        <translation>封装长度 L</translation>
    </message>
    <message>
        <source>Ledge width W1</source>
        <translation>凸台宽度 W1</translation>
    </message>
    <message>
        <source>Hole diameter D_H</source>
        <translation>孔径 D_H</translation>
    </message>
    <message>
        <source>Screw diameter D_M</source>
        <translation>螺钉直径 D_M</translation>
    </message>
    <message>
        <source>Hole spacing, side a</source>
        <translation>孔距，边 a</translation>
    </message>
    <message>
        <source>Hole spacing, side b</source>
        <translation>孔距，边 b</translation>
    </message>
    <message>
        <source>= W</source>
        <translation>= W</translation>
    </message>
    <message>
        <source>L empty: the package is square (L = W). R_S = √(a² + b²) / 2.</source>
        <translation>L 为空：封装为正方形 (L = W)。R_S = √(a² + b²) / 2。</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>x-axis skew ψx (eq. 2)</source>
        <translation>x 轴偏斜 ψx（式 2）</translation>
    </message>
    <message>
        <source>y-axis skew ψy (eq. 3)</source>
        <translation>y 轴偏斜 ψy（式 3）</translation>
    </message>
    <message>
        <source>screw radius R_S</source>
        <translation>螺钉半径 R_S</translation>
    </message>
    <message>
        <source>z-axis skew ψz (eq. 4)</source>
        <translation>z 轴偏斜 ψz（式 4）</translation>
    </message>
    <message>
        <source>system Ψ_SYS</source>
        <translation>系统 Ψ_SYS</translation>
    </message>
    <message>
        <source>IMU Ψ_IMU</source>
        <translation>IMU Ψ_IMU</translation>
    </message>
    <message>
        <source>total Ψ_T (eq. 1)</source>
        <translation>总计 Ψ_T（式 1）</translation>
    </message>
    <message>
        <source>Eq. 4 uses the radial clearance (D_H − D_M)/2, as the article&apos;s own worked example does (its typeset form gives 3.64 deg). The article rounds ψz to 0.8 deg and prints 1.28 deg; unrounded the total is 1.30 deg.</source>
        <translation>式 4 使用径向间隙 (D_H − D_M)/2，与文章自己的算例一致（按其排版公式得 3.64°）。文章将 ψz 取整为 0.8° 并给出 1.28°；不取整时总计为 1.30°。</translation>
    </message>
    <message>
        <source>Contributions</source>
        <translation>各项贡献</translation>
    </message>
    <message>
        <source>%1 mm must exceed the screw diameter D_M %2 mm (the clearance must be &gt; 0)</source>
        <translation>%1 mm 必须大于螺钉直径 D_M %2 mm（间隙必须 &gt; 0）</translation>
    </message>
    <message>
        <source>%1 mm must exceed the ledge width W1 %2 mm</source>
        <translation>%1 mm 必须大于凸台宽度 W1 %2 mm</translation>
    </message>
    <message>
        <source>atan(dH / (W − W1))</source>
        <translation>atan(dH / (W − W1))</translation>
    </message>
    <message>
        <source>atan(dH / (L − W1))</source>
        <translation>atan(dH / (L − W1))</translation>
    </message>
    <message>
        <source>√(a² + b²) / 2</source>
        <translation>√(a² + b²) / 2</translation>
    </message>
    <message>
        <source>2 atan(((D_H − D_M)/2) / (2 R_S))</source>
        <translation>2 atan(((D_H − D_M)/2) / (2 R_S))</translation>
    </message>
    <message>
        <source>largest of the three</source>
        <translation>三者中的最大值</translation>
    </message>
    <message>
        <source>data sheet</source>
        <translation>数据手册</translation>
    </message>
    <message>
        <source>√(Ψ_IMU² + Ψ_SYS²)</source>
        <translation>√(Ψ_IMU² + Ψ_SYS²)</translation>
    </message>
    <message>
        <source>Ψ_T = —</source>
        <translation>Ψ_T = —</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>无结果：请更正标红的字段。</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>无结果：%1</translation>
    </message>
    <message>
        <source>atan(%1 / (%2 − %3))</source>
        <translation>atan(%1 / (%2 − %3))</translation>
    </message>
    <message>
        <source>atan(%1 / (%2 − %3))%4</source>
        <translation>atan(%1 / (%2 − %3))%4</translation>
    </message>
    <message>
        <source>  [L = W]</source>
        <translation>  [L = W]</translation>
    </message>
    <message>
        <source>√(%1² + %2²) / 2</source>
        <translation>√(%1² + %2²) / 2</translation>
    </message>
    <message>
        <source>2 atan(((%1 − %2)/2) / (2 R_S))</source>
        <translation>2 atan(((%1 − %2)/2) / (2 R_S))</translation>
    </message>
    <message>
        <source>largest of the three (%1)</source>
        <translation>三者中的最大值（%1）</translation>
    </message>
    <message>
        <source>Ψ_T = %1 deg</source>
        <translation>Ψ_T = %1°</translation>
    </message>
    <message>
        <source>ψx</source>
        <translation>ψx</translation>
    </message>
    <message>
        <source>ψy</source>
        <translation>ψy</translation>
    </message>
    <message>
        <source>ψz</source>
        <translation>ψz</translation>
    </message>
    <message>
        <source>Ψ_IMU</source>
        <translation>Ψ_IMU</translation>
    </message>
    <message>
        <source>Ψ_T</source>
        <translation>Ψ_T</translation>
    </message>
    <message>
        <source>Total misalignment after installation; the system&apos;s part is governed by the %1 axis.</source>
        <translation>安装后的总失准角；系统部分由 %1 轴决定。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::CalculatorsPage</name>
    <message>
        <source>Misalignment budget</source>
        <translation>失准角误差预算</translation>
    </message>
    <message>
        <source>Maneuver requirement</source>
        <translation>机动要求</translation>
    </message>
    <message>
        <source>Averaging time</source>
        <translation>平均时间</translation>
    </message>
</context>
<context>
    <name>imualign::ui::DesignPage</name>
    <message>
        <source>Profile designer</source>
        <translation>配置设计器</translation>
    </message>
    <message>
        <source>The calibration profile that meets an accuracy goal on a station in the least table time (imualign plan --design-profile).</source>
        <translation>在测试台上以最短转台时间达到精度目标的校准配置（imualign plan --design-profile）。</translation>
    </message>
    <message>
        <source>Default goal</source>
        <translation>默认目标</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Station and goal</source>
        <translation>测试台与目标</translation>
    </message>
    <message>
        <source>station file (empty: the built-in simulated station)</source>
        <translation>测试台文件（留空：内置仿真测试台）</translation>
    </message>
    <message>
        <source>Station file</source>
        <translation>测试台文件</translation>
    </message>
    <message>
        <source>Alignment accuracy goal Ψ_T</source>
        <translation>对准精度目标 Ψ_T</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>噪声比 k</translation>
    </message>
    <message>
        <source>× below the goal</source>
        <translation>× 低于目标</translation>
    </message>
    <message>
        <source>Gyro noise</source>
        <translation>陀螺噪声</translation>
    </message>
    <message>
        <source>White noise of an angle random walk</source>
        <translation>角度随机游走的白噪声</translation>
    </message>
    <message>
        <source>A static recording of a unit of the type (deg/s)</source>
        <translation>同型号被测件的一段静态记录（°/s）</translation>
    </message>
    <message>
        <source>Angle random walk N</source>
        <translation>角度随机游走 N</translation>
    </message>
    <message>
        <source>deg/√h</source>
        <translation>°/√h</translation>
    </message>
    <message>
        <source>recording file</source>
        <translation>记录文件</translation>
    </message>
    <message>
        <source>Static recording</source>
        <translation>静态记录</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <source>Column</source>
        <translation>列</translation>
    </message>
    <message>
        <source>1-based</source>
        <translation>从 1 开始</translation>
    </message>
    <message>
        <source>Options</source>
        <translation>选项</translation>
    </message>
    <message>
        <source>Calibration windows sized by the goal alone</source>
        <translation>校准窗口仅按目标确定</translation>
    </message>
    <message>
        <source>Calibration windows as quiet as the default profile&apos;s</source>
        <translation>校准窗口的噪声与默认配置相同或更低</translation>
    </message>
    <message>
        <source>Calibration windows as quiet as the short profile&apos;s</source>
        <translation>校准窗口的噪声与快速配置相同或更低</translation>
    </message>
    <message>
        <source>Whole table revolutions in every window</source>
        <translation>每个窗口包含整数圈转台旋转</translation>
    </message>
    <message>
        <source>Operator time per mount prompt</source>
        <translation>每次安装提示的操作员时间</translation>
    </message>
    <message>
        <source>s</source>
        <translation>秒</translation>
    </message>
    <message>
        <source>Design</source>
        <translation>设计</translation>
    </message>
    <message>
        <source>Designed profile</source>
        <translation>设计出的配置</translation>
    </message>
    <message>
        <source>rate (every axis)</source>
        <translation>角速率（每个轴）</translation>
    </message>
    <message>
        <source>ramps ~ w, averaging ~ 1 / w²</source>
        <translation>加减速 ~ w，平均 ~ 1 / w²</translation>
    </message>
    <message>
        <source>calibration window</source>
        <translation>校准窗口</translation>
    </message>
    <message>
        <source>+ - - + per axis</source>
        <translation>每轴 + - - +</translation>
    </message>
    <message>
        <source>verification window</source>
        <translation>验证窗口</translation>
    </message>
    <message>
        <source>+ - per axis</source>
        <translation>每轴 + -</translation>
    </message>
    <message>
        <source>static capture</source>
        <translation>静态采集</translation>
    </message>
    <message>
        <source>ramps</source>
        <translation>加减速</translation>
    </message>
    <message>
        <source>|Δw| / a</source>
        <translation>|Δw| / a</translation>
    </message>
    <message>
        <source>settles</source>
        <translation>稳定</translation>
    </message>
    <message>
        <source>averaging</source>
        <translation>平均</translation>
    </message>
    <message>
        <source>prompts</source>
        <translation>提示</translation>
    </message>
    <message>
        <source>predicted table time</source>
        <translation>预计转台时间</translation>
    </message>
    <message>
        <source>the engine&apos;s physical minimum</source>
        <translation>运行引擎的物理最小值</translation>
    </message>
    <message>
        <source>Save profile…</source>
        <translation>保存配置…</translation>
    </message>
    <message>
        <source>Recording: required (choose a static recording, or use an angle random walk)</source>
        <translation>记录：必填（请选择一段静态记录，或改用角度随机游走）</translation>
    </message>
    <message>
        <source>Recording: no white-noise part in its Allan deviation to size from</source>
        <translation>记录：其 Allan 偏差中没有可用于确定时间的白噪声部分</translation>
    </message>
    <message>
        <source>Recording: %1</source>
        <translation>记录：%1</translation>
    </message>
    <message>
        <source>must be &lt; 90</source>
        <translation>必须 &lt; 90</translation>
    </message>
    <message>
        <source>Correct the fields marked in red.</source>
        <translation>请更正标红的字段。</translation>
    </message>
    <message>
        <source>No profile meets the goal: %1</source>
        <translation>没有配置能达到该目标：%1</translation>
    </message>
    <message>
        <source>Station: %1</source>
        <translation>测试台：%1</translation>
    </message>
    <message>
        <source>%1 s of table time</source>
        <translation>转台时间 %1 秒</translation>
    </message>
    <message>
        <source>%1 windows on 3 mounts; save the profile to run it.</source>
        <translation>3 次安装共 %1 个窗口；保存配置后即可运行。</translation>
    </message>
    <message>
        <source>%1 deg/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 × %2 s = %3 s</source>
        <translation>%1 × %2 秒 = %3 秒</translation>
    </message>
    <message>
        <source>No design</source>
        <translation>无设计结果</translation>
    </message>
    <message>
        <source>Cannot write &apos;%1&apos;: %2</source>
        <translation>无法写入“%1”：%2</translation>
    </message>
    <message>
        <source>Saved to %1; it loads with imualign run --profile FILE.</source>
        <translation>已保存到 %1；可通过 imualign run --profile 文件 加载。</translation>
    </message>
    <message>
        <source>Save the designed profile</source>
        <translation>保存设计出的配置</translation>
    </message>
    <message>
        <source>Profiles (*.json)</source>
        <translation>配置文件 (*.json)</translation>
    </message>
</context>
<context>
    <name>imualign::ui::DevicePanel</name>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: checking…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 中央数据库：正在检查…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Rate table: connecting…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 转台：正在连接…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: NOT ANSWERING — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 转台：无响应 — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: opening the port…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 槽位 %1：正在打开端口…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: not in use</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 槽位 %1：未使用</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 槽位 %1：空闲</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Slot %1: streaming %L2/s, %L3 dropped</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; 槽位 %1：数据流 %L2/s，丢失 %L3</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Slot %1: %2</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 槽位 %1：%2</translation>
    </message>
    <message>
        <source>port vanished</source>
        <translation>端口已消失</translation>
    </message>
    <message>
        <source>silent</source>
        <translation>无数据</translation>
    </message>
    <message>
        <source>not open</source>
        <translation>未打开</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Rate table: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 转台：空闲</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Slot %1: closed after the run, %2</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 槽位 %1：测试后已关闭，%2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: not connected</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 转台：未连接</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Rate table: stopped</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; 转台：已停止</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: NOT ANSWERING — the stop was not confirmed: %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 转台：无响应 — 停止未被确认：%1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Rate table: DID NOT CONFIRM THE STOP — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 转台：未确认停止 — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: not configured</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 中央数据库：未配置</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: %1</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 中央数据库：%1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Central database: all runs sent</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 中央数据库：所有测试均已发送</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;●&lt;/span&gt; Central database: &lt;b&gt;%2&lt;/b&gt;</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;●&lt;/span&gt; 中央数据库：&lt;b&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;span style=&apos;font-size:11pt; color:#52606d&apos;&gt;last error: %1&lt;/span&gt;</source>
        <translation>&lt;br&gt;&lt;span style=&apos;font-size:11pt; color:#52606d&apos;&gt;最近的错误：%1&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: connecting…</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 温箱：正在连接…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: not used by this profile</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 温箱：本测试配置不使用</translation>
    </message>
    <message>
        <source>%1 · map %2</source>
        <translation>%1 · 映射 %2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; Chamber: idle</source>
        <translation>&lt;span style=&apos;color:#9fb3c8&apos;&gt;●&lt;/span&gt; 温箱：空闲</translation>
    </message>
    <message>
        <source>DOOR OPEN</source>
        <translation>箱门打开</translation>
    </message>
    <message>
        <source>OVER-TEMPERATURE LIMIT</source>
        <translation>超温限值</translation>
    </message>
    <message>
        <source>UNDER-TEMPERATURE LIMIT</source>
        <translation>低温限值</translation>
    </message>
    <message>
        <source>ALARM %1</source>
        <translation>报警 %1</translation>
    </message>
    <message>
        <source>ALARM</source>
        <translation>报警</translation>
    </message>
    <message>
        <source>%1 °C, set point %2 °C, %3, %4</source>
        <translation>%1 °C，设定点 %2 °C，%3，%4</translation>
    </message>
    <message>
        <source>ramp %1 °C/min</source>
        <translation>升降温速率 %1 °C/min</translation>
    </message>
    <message>
        <source>no ramp</source>
        <translation>无速率控制</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Chamber: %1, door closed</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; 温箱：%1，箱门关闭</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;%1&lt;/b&gt; — %2</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 温箱：&lt;b&gt;%1&lt;/b&gt; — %2</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;FAULT&lt;/b&gt; — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 温箱：&lt;b&gt;故障&lt;/b&gt; — %1</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Chamber: sent to its safe set point</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; 温箱：已设到安全设定点</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; Chamber: &lt;b&gt;SAFE STATE FAILED&lt;/b&gt; — %1</source>
        <translation>&lt;span style=&apos;color:#c62828&apos;&gt;●&lt;/span&gt; 温箱：&lt;b&gt;安全状态设置失败&lt;/b&gt; — %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::EngineerSession</name>
    <message>
        <source>Too many wrong passwords: sign-in is locked for %1 s more.</source>
        <translation>密码错误次数过多：登录还将锁定 %1 秒。</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>请输入用户名。</translation>
    </message>
    <message>
        <source>No engineer is set up on this station. Add one with: imualign db user add NAME --role engineer --db %1</source>
        <translation>本测试台尚未设置工程师账户。请用以下命令添加：imualign db user add NAME --role engineer --db %1</translation>
    </message>
    <message>
        <source>Wrong user name or password. Sign-in is locked for %1 s.</source>
        <translation>用户名或密码错误。登录已锁定 %1 秒。</translation>
    </message>
    <message numerus="yes">
        <source>Wrong user name or password (%n attempt(s) left before a %1 s lockout).</source>
        <translation>
            <numerusform>用户名或密码错误（再错 %n 次将锁定 %1 秒）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot check the password: %1</source>
        <translation>无法验证密码：%1</translation>
    </message>
    <message>
        <source>Sign in as an engineer first.</source>
        <translation>请先以工程师身份登录。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::EngineeringView</name>
    <message>
        <source>Profile</source>
        <translation>测试配置</translation>
    </message>
    <message>
        <source>Device settings</source>
        <translation>设备设置</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>审计日志</translation>
    </message>
    <message>
        <source>Signed in as %1 (engineer). Changes are recorded in the audit log.</source>
        <translation>已以 %1（工程师）身份登录。所有更改均记录在审计日志中。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::HistoryView</name>
    <message>
        <source>Run history</source>
        <translation>测试历史</translation>
    </message>
    <message>
        <source>no results database</source>
        <translation>无结果数据库</translation>
    </message>
    <message>
        <source>results database %1</source>
        <translation>结果数据库 %1</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>part of a serial</source>
        <translation>序列号的一部分</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>开始时间</translation>
    </message>
    <message>
        <source>Only runs started on these UTC dates (both days included)</source>
        <translation>仅显示在这些 UTC 日期开始的测试（含首尾两天）</translation>
    </message>
    <message>
        <source>UTC dates, both days included</source>
        <translation>UTC 日期，含首尾两天</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Any</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>Aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>Pass, Fail, Error: runs with a unit of that verdict (the unit of the serial, when one is given). Aborted: runs that were aborted.</source>
        <translation>合格、不合格、错误：含有该判定被测件的测试（若给出序列号，则指该序列号的被测件）。已中止：被中止的测试。</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>All stations</source>
        <translation>所有测试台</translation>
    </message>
    <message>
        <source>Dismiss</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Show more</source>
        <translation>显示更多</translation>
    </message>
    <message>
        <source>Export matrix…</source>
        <translation>导出矩阵…</translation>
    </message>
    <message>
        <source>The selected unit&apos;s M⁻¹ as JSON, CSV or a C header, as `imualign db export` writes it</source>
        <translation>所选被测件的 M⁻¹，格式为 JSON、CSV 或 C 头文件，与 `imualign db export` 的输出相同</translation>
    </message>
    <message>
        <source>Certificate PDF…</source>
        <translation>证书 PDF…</translation>
    </message>
    <message>
        <source>The selected unit&apos;s calibration certificate, as `imualign report unit` writes it</source>
        <translation>所选被测件的校准证书，与 `imualign report unit` 的输出相同</translation>
    </message>
    <message>
        <source>Run report PDF…</source>
        <translation>测试报告 PDF…</translation>
    </message>
    <message>
        <source>The run&apos;s report, as `imualign report run` writes it</source>
        <translation>该测试的报告，与 `imualign report run` 的输出相同</translation>
    </message>
    <message>
        <source>No runs to show.</source>
        <translation>没有可显示的测试。</translation>
    </message>
    <message>
        <source>Cannot find the results database: %1</source>
        <translation>找不到结果数据库：%1</translation>
    </message>
    <message>
        <source>The results database %1 is gone: it was there at the last refresh (moved, renamed or removed?)</source>
        <translation>结果数据库 %1 已不存在：上次刷新时它还在（被移动、重命名或删除？）</translation>
    </message>
    <message>
        <source>No runs yet.
The results database %1 does not exist: the first run creates it.</source>
        <translation>尚无测试。
结果数据库 %1 不存在：第一次测试时会创建它。</translation>
    </message>
    <message>
        <source>No runs</source>
        <translation>没有测试</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>正在加载…</translation>
    </message>
    <message>
        <source>Cannot read the results database: %1</source>
        <translation>无法读取结果数据库：%1</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s)</source>
        <translation>
            <numerusform>%n 次测试</numerusform>
        </translation>
    </message>
    <message>
        <source>Showing %1 of %2 runs</source>
        <translation>显示 %2 次测试中的 %1 次</translation>
    </message>
    <message>
        <source>Show run</source>
        <translation>显示测试</translation>
    </message>
    <message>
        <source>Select a run to see its units, matrices and steps.</source>
        <translation>请选择一次测试以查看其被测件、矩阵和步骤。</translation>
    </message>
    <message>
        <source>No run matches the filters.</source>
        <translation>没有符合筛选条件的测试。</translation>
    </message>
    <message>
        <source>The run could not be read.</source>
        <translation>无法读取该测试。</translation>
    </message>
    <message>
        <source>%1 did not pass (%2): only a passing unit&apos;s M⁻¹ is exported.</source>
        <translation>%1 未通过（%2）：只导出合格被测件的 M⁻¹。</translation>
    </message>
    <message>
        <source> Reason: %1</source>
        <translation> 原因：%1</translation>
    </message>
    <message>
        <source>%1 has no matrix in this run.</source>
        <translation>%1 在本次测试中没有矩阵。</translation>
    </message>
    <message>
        <source>no results database: %1</source>
        <translation>无结果数据库：%1</translation>
    </message>
    <message>
        <source>run %1 is no longer in %2</source>
        <translation>测试 %1 已不在 %2 中</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Export matrix</source>
        <translation>导出矩阵</translation>
    </message>
    <message>
        <source>%1: run %2 has no unit in slot %3</source>
        <translation>%1：测试 %2 的槽位 %3 中没有被测件</translation>
    </message>
    <message>
        <source>%1: %2 did not pass in run %3 (%4): only a passing unit&apos;s M⁻¹ is exported</source>
        <translation>%1：%2 在测试 %3 中未通过（%4）：只导出合格被测件的 M⁻¹</translation>
    </message>
    <message>
        <source>%1: %2 has no matrix in run %3</source>
        <translation>%1：%2 在测试 %3 中没有矩阵</translation>
    </message>
    <message>
        <source>%1: cannot write &apos;%2&apos;: %3</source>
        <translation>%1：无法写入“%2”：%3</translation>
    </message>
    <message>
        <source>Wrote %1: M⁻¹ of %2 (run %3) as %4.</source>
        <translation>已写入 %1：%2 的 M⁻¹（测试 %3），格式为 %4。</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>证书</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1 (%n page(s)): certificate of %2, run %3.</source>
        <translation>
            <numerusform>已写入 %1（%n 页）：%2 的证书，测试 %3。</numerusform>
        </translation>
    </message>
    <message>
        <source>Run report</source>
        <translation>测试报告</translation>
    </message>
    <message numerus="yes">
        <source>Wrote %1 (%n page(s)): report of run %2.</source>
        <translation>
            <numerusform>已写入 %1（%n 页）：测试 %2 的报告。</numerusform>
        </translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <source>C header (*.h)</source>
        <translation>C 头文件 (*.h)</translation>
    </message>
    <message>
        <source>Export the M⁻¹ of %1</source>
        <translation>导出 %1 的 M⁻¹</translation>
    </message>
    <message>
        <source>Certificate of %1</source>
        <translation>%1 的证书</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF 文件 (*.pdf)</translation>
    </message>
    <message>
        <source>Report of run %1</source>
        <translation>测试 %1 的报告</translation>
    </message>
</context>
<context>
    <name>imualign::ui::InstructionBand</name>
    <message>
        <source>Continue</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Continuing…</source>
        <translation>正在继续…</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>确认</translation>
    </message>
    <message>
        <source>Acknowledge: the band shows the next action again</source>
        <translation>确认：提示栏重新显示下一步操作</translation>
    </message>
    <message>
        <source>In simulation the simulated operator continues</source>
        <translation>仿真中由模拟操作员继续</translation>
    </message>
</context>
<context>
    <name>imualign::ui::LivePlot</name>
    <message>
        <source>Click: this unit alone / all units</source>
        <translation>单击：仅显示此被测件 / 显示全部</translation>
    </message>
    <message>
        <source>no data yet</source>
        <translation>尚无数据</translation>
    </message>
    <message>
        <source>now</source>
        <translation>现在</translation>
    </message>
    <message>
        <source>−%1 s</source>
        <translation>−%1 秒</translation>
    </message>
</context>
<context>
    <name>imualign::ui::LivePlotPanel</name>
    <message>
        <source>LIVE RATES  &lt;span style=&apos;font-weight:400; letter-spacing:0px&apos;&gt;°/s, last 30 s&lt;/span&gt;</source>
        <translation>实时角速率  &lt;span style=&apos;font-weight:400; letter-spacing:0px&apos;&gt;°/s，最近 30 秒&lt;/span&gt;</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:%1&apos;&gt;━━&lt;/span&gt; gyro x &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;━━&lt;/span&gt; gyro y &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;━━&lt;/span&gt; gyro z &amp;nbsp; &lt;span style=&apos;color:%4; font-weight:900&apos;&gt;██&lt;/span&gt; table</source>
        <translation>&lt;span style=&apos;color:%1&apos;&gt;━━&lt;/span&gt; 陀螺 x &amp;nbsp; &lt;span style=&apos;color:%2&apos;&gt;━━&lt;/span&gt; 陀螺 y &amp;nbsp; &lt;span style=&apos;color:%3&apos;&gt;━━&lt;/span&gt; 陀螺 z &amp;nbsp; &lt;span style=&apos;color:%4; font-weight:900&apos;&gt;██&lt;/span&gt; 转台</translation>
    </message>
    <message>
        <source>Table —</source>
        <translation>转台 —</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>槽位 %1 · %2</translation>
    </message>
    <message>
        <source>Table %1 °/s</source>
        <translation>转台 %1 °/s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::MainWindow</name>
    <message>
        <source>imualign — IMU alignment station</source>
        <translation>imualign — IMU 对准测试台</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史记录</translation>
    </message>
    <message>
        <source>Static noise</source>
        <translation>静态噪声</translation>
    </message>
    <message>
        <source>Calculators</source>
        <translation>计算器</translation>
    </message>
    <message>
        <source>Engineering</source>
        <translation>工程</translation>
    </message>
    <message>
        <source>Profile not taken</source>
        <translation>测试配置未采用</translation>
    </message>
    <message>
        <source>The operator view keeps its profile: %1</source>
        <translation>操作员界面保留其测试配置：%1</translation>
    </message>
    <message>
        <source>Station not taken</source>
        <translation>测试台未采用</translation>
    </message>
    <message>
        <source>The operator view keeps its station: %1</source>
        <translation>操作员界面保留其测试台：%1</translation>
    </message>
    <message>
        <source>%1 (engineer)  ·  Sign out</source>
        <translation>%1（工程师）  ·  退出登录</translation>
    </message>
    <message>
        <source>Engineer sign-in</source>
        <translation>工程师登录</translation>
    </message>
    <message>
        <source>A run is in progress</source>
        <translation>测试正在进行</translation>
    </message>
    <message>
        <source>Closing aborts the run: the table is stopped and the run is recorded as aborted.</source>
        <translation>关闭将中止测试：转台会停止，测试记录为已中止。</translation>
    </message>
    <message>
        <source>Keep running</source>
        <translation>继续运行</translation>
    </message>
    <message>
        <source>Abort the run and close</source>
        <translation>中止测试并关闭</translation>
    </message>
    <message>
        <source>Profile designer</source>
        <translation>配置设计器</translation>
    </message>
    <message>
        <source>Temperature models</source>
        <translation>温度模型</translation>
    </message>
</context>
<context>
    <name>imualign::ui::NoisePage</name>
    <message>
        <source>%1 samples at %2 Hz (%3 s)</source>
        <translation>%2 Hz 下 %1 个采样（%3 秒）</translation>
    </message>
    <message>
        <source>Static capture noise</source>
        <translation>静态采集噪声</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>被测件</translation>
    </message>
    <message>
        <source>Open recording…</source>
        <translation>打开记录…</translation>
    </message>
    <message>
        <source>Noise terms (IEEE 952 read-offs)</source>
        <translation>噪声项（按 IEEE 952 读取）</translation>
    </message>
    <message>
        <source>ARW (deg/√h)</source>
        <translation>ARW (°/√h)</translation>
    </message>
    <message>
        <source>BI (deg/h)</source>
        <translation>BI (°/h)</translation>
    </message>
    <message>
        <source>BI at τ (s)</source>
        <translation>BI 所在 τ (s)</translation>
    </message>
    <message>
        <source>RRW (deg/h/√h)</source>
        <translation>RRW (°/h/√h)</translation>
    </message>
    <message>
        <source>angle random walk: the slope -1/2 line at tau = 1 s</source>
        <translation>角度随机游走：斜率 −1/2 的直线在 τ = 1 s 处的值</translation>
    </message>
    <message>
        <source>bias instability: the curve&apos;s minimum / 0.664</source>
        <translation>零偏不稳定性：曲线最小值 / 0.664</translation>
    </message>
    <message>
        <source>rate random walk: the slope +1/2 line at tau = 3 s</source>
        <translation>速率随机游走：斜率 +1/2 的直线在 τ = 3 s 处的值</translation>
    </message>
    <message>
        <source>gyro x</source>
        <translation>陀螺 x</translation>
    </message>
    <message>
        <source>gyro y</source>
        <translation>陀螺 y</translation>
    </message>
    <message>
        <source>gyro z</source>
        <translation>陀螺 z</translation>
    </message>
    <message>
        <source>≤: the curve does not have the term&apos;s slope there; the read-off bounds the term.</source>
        <translation>≤：曲线在该处不具有该项的斜率；读数只是该项的上界。</translation>
    </message>
    <message>
        <source>Averaging decision</source>
        <translation>平均时间决策</translation>
    </message>
    <message>
        <source>rate (deg/s)</source>
        <translation>角速率 (°/s)</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <source>basis</source>
        <translation>依据</translation>
    </message>
    <message>
        <source>this run</source>
        <translation>本次测试</translation>
    </message>
    <message>
        <source>run %1</source>
        <translation>测试 %1</translation>
    </message>
    <message>
        <source>slot %1 · %2</source>
        <translation>槽位 %1 · %2</translation>
    </message>
    <message>
        <source>Static capture of %1, slot %2 (%3): %4</source>
        <translation>%1 的静态采集，槽位 %2（%3）：%4</translation>
    </message>
    <message>
        <source>No static capture for %1 in %2</source>
        <translation>%2 中没有 %1 的静态采集</translation>
    </message>
    <message>
        <source>No static capture for %1: %2</source>
        <translation>没有 %1 的静态采集：%2</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1：无法打开：%2</translation>
    </message>
    <message>
        <source> (read up to the damage: %1)</source>
        <translation>（读取到损坏处为止：%1）</translation>
    </message>
    <message>
        <source> (run.json beside it unreadable: %1)</source>
        <translation>（旁边的 run.json 无法读取：%1）</translation>
    </message>
    <message>
        <source>static capture window of run %1</source>
        <translation>测试 %1 的静态采集窗口</translation>
    </message>
    <message>
        <source>whole recording</source>
        <translation>整个记录</translation>
    </message>
    <message>
        <source>%1: the sample rate must be &gt; 0 Hz</source>
        <translation>%1：采样率必须 &gt; 0 Hz</translation>
    </message>
    <message>
        <source>text lines at %1 Hz</source>
        <translation>%1 Hz 的文本行</translation>
    </message>
    <message>
        <source>%1: only %2 samples in the static capture (at least 64 needed)</source>
        <translation>%1：静态采集中只有 %2 个采样（至少需要 64 个）</translation>
    </message>
    <message>
        <source>%1, %2: %3%4</source>
        <translation>%1，%2：%3%4</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Open a raw recording</source>
        <translation>打开原始记录</translation>
    </message>
    <message>
        <source>Recordings (*.imr *.csv *.txt);;All files (*)</source>
        <translation>记录文件 (*.imr *.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>采样率</translation>
    </message>
    <message>
        <source>Sample rate of the text lines (Hz):</source>
        <translation>文本行的采样率 (Hz)：</translation>
    </message>
    <message>
        <source>No static capture yet</source>
        <translation>尚无静态采集</translation>
    </message>
    <message>
        <source>Run a calibration, or open a raw recording.</source>
        <translation>请进行一次校准，或打开一个原始记录。</translation>
    </message>
    <message>
        <source>%1 s at %2 deg/s</source>
        <translation>%2 °/s 下 %1 秒</translation>
    </message>
    <message>
        <source>No averaging decision: it comes with a finished run (a recording opened from disk has none).</source>
        <translation>没有平均时间决策：它随完成的测试产生（从磁盘打开的记录没有该决策）。</translation>
    </message>
    <message>
        <source>This unit cannot meet the goal: %1</source>
        <translation>该被测件无法达到目标：%1</translation>
    </message>
    <message>
        <source>Marked on the plot as dashed lines.</source>
        <translation>在图中以虚线标出。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::OperatorView</name>
    <message>
        <source>Simulate</source>
        <translation>仿真</translation>
    </message>
    <message>
        <source>Simulate: engineer only</source>
        <translation>仿真：仅限工程师</translation>
    </message>
    <message>
        <source>Run against imualign-sim (simulated table and IMUs) instead of the station&apos;s devices</source>
        <translation>使用 imualign-sim（仿真转台和 IMU）代替测试台的设备运行</translation>
    </message>
    <message>
        <source>This station file drives real devices: only a signed-in engineer may run it simulated</source>
        <translation>该测试台文件驱动真实设备：只有已登录的工程师才能以仿真方式运行</translation>
    </message>
    <message numerus="yes">
        <source>Station %1  ·  fixture %2 (%n slots)  ·  profile %3 %4</source>
        <translation>
            <numerusform>测试台 %1  ·  工装 %2（%n 个槽位）  ·  测试配置 %3 %4</numerusform>
        </translation>
    </message>
    <message>
        <source>a run is in progress: the profile changes after it</source>
        <translation>测试正在进行：测试配置将在测试结束后更换</translation>
    </message>
    <message>
        <source>a run is in progress: the station changes after it</source>
        <translation>测试正在进行：测试台将在测试结束后更换</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>已被操作员中止</translation>
    </message>
    <message>
        <source>STATION NOT READY</source>
        <translation>测试台未就绪</translation>
    </message>
    <message>
        <source>IMU alignment test</source>
        <translation>IMU 对准测试</translation>
    </message>
    <message>
        <source>Units on the fixture</source>
        <translation>工装上的被测件</translation>
    </message>
    <message>
        <source>START</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Unload –
scan next batch</source>
        <translation>卸载 –
扫描下一批</translation>
    </message>
    <message>
        <source>ABORT</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>%v of %m steps</source>
        <translation>第 %v 步，共 %m 步</translation>
    </message>
    <message>
        <source>Previous batch: no longer on the fixture</source>
        <translation>上一批：已不在工装上</translation>
    </message>
    <message>
        <source>Refused: fill the slots in order (slot %1 is empty)</source>
        <translation>已拒绝：请按顺序填写槽位（槽位 %1 为空）</translation>
    </message>
    <message>
        <source>Scan the serial number of each unit on the fixture first</source>
        <translation>请先扫描工装上每个被测件的序列号</translation>
    </message>
    <message>
        <source>CANNOT START</source>
        <translation>无法开始</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在开始…</translation>
    </message>
    <message>
        <source>The station is not ready: call the engineer</source>
        <translation>测试台未就绪：请联系工程师</translation>
    </message>
    <message>
        <source>Slot 1 first; a scan replaces the field&apos;s text.</source>
        <translation>先扫槽位 1；扫描会替换输入框中的内容。</translation>
    </message>
    <message>
        <source>Then press “Unload – scan next batch”, or scan the next batch&apos;s slot 1.</source>
        <translation>然后按“卸载 – 扫描下一批”，或直接扫描下一批的槽位 1。</translation>
    </message>
    <message>
        <source>Simulation: the simulated operator remounts the fixture and continues.</source>
        <translation>仿真：模拟操作员重新安装工装并继续。</translation>
    </message>
    <message>
        <source>Remount the fixture, then press Continue  ·  waiting for operator %1</source>
        <translation>重新安装工装，然后按“继续”  ·  等待操作员 %1</translation>
    </message>
    <message>
        <source>ABORT stops the table at once.</source>
        <translation>“中止”会立即停止转台。</translation>
    </message>
    <message>
        <source>About %L1 s left</source>
        <translation>约剩 %L1 秒</translation>
    </message>
    <message>
        <source>RUN STOPPED</source>
        <translation>测试已停止</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; Rate table: connected</source>
        <translation>&lt;span style=&apos;color:#1b873f&apos;&gt;●&lt;/span&gt; 转台：已连接</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>正在计算…</translation>
    </message>
    <message>
        <source>&lt;span style=&apos;color:#ffb020&apos;&gt;●&lt;/span&gt; Rate table: stopping</source>
        <translation>&lt;span style=&apos;color:#ffb020&apos;&gt;●&lt;/span&gt; 转台：正在停止</translation>
    </message>
    <message>
        <source>Waiting for the operator</source>
        <translation>等待操作员</translation>
    </message>
    <message>
        <source>STATION FAULT</source>
        <translation>测试台故障</translation>
    </message>
    <message>
        <source>Finished %1</source>
        <translation>完成于 %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n units passed</source>
        <translation>
            <numerusform>%n 个被测件中 %1 个合格</numerusform>
        </translation>
    </message>
    <message>
        <source>finished %1</source>
        <translation>完成于 %1</translation>
    </message>
    <message>
        <source>run %1, recorded in %2</source>
        <translation>测试 %1，已记录于 %2</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>槽位 %1 · %2</translation>
    </message>
    <message>
        <source>Soaking: %1 left</source>
        <translation>恒温：剩余 %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::OutboxPoller</name>
    <message>
        <source>no station database yet</source>
        <translation>尚无测试台数据库</translation>
    </message>
</context>
<context>
    <name>imualign::ui::PlanForm</name>
    <message>
        <source>ADIS16485 model (data sheet: ARW 0.3 deg/√h, BI 6 deg/h)</source>
        <translation>ADIS16485 模型（数据手册：ARW 0.3 °/√h，BI 6 °/h）</translation>
    </message>
    <message>
        <source>Poor gyro model (BI 150 deg/h: floor above Example 3&apos;s limit)</source>
        <translation>劣质陀螺模型（BI 150 °/h：底值高于示例 3 的限值）</translation>
    </message>
    <message>
        <source>Averaging time</source>
        <translation>平均时间</translation>
    </message>
    <message>
        <source>Article Example 3: 100 deg/s on the table, a 0.1 deg alignment goal, noise 10 times below it; how long to average the ADIS16485&apos;s outputs.</source>
        <translation>文章示例 3：转台 100 °/s，对准目标 0.1°，噪声低于目标 10 倍；ADIS16485 的输出需要平均多长时间。</translation>
    </message>
    <message>
        <source>Load Example 3</source>
        <translation>载入示例 3</translation>
    </message>
    <message>
        <source>Goal</source>
        <translation>目标</translation>
    </message>
    <message>
        <source>Table rate ω_TR</source>
        <translation>转台角速率 ω_TR</translation>
    </message>
    <message>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Alignment accuracy goal Ψ_T</source>
        <translation>对准精度目标 Ψ_T</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>噪声比 k</translation>
    </message>
    <message>
        <source>× below the goal</source>
        <translation>× 低于目标</translation>
    </message>
    <message>
        <source>Gyro noise</source>
        <translation>陀螺噪声</translation>
    </message>
    <message>
        <source>White noise of an angle random walk</source>
        <translation>角度随机游走的白噪声</translation>
    </message>
    <message>
        <source>An Allan deviation curve</source>
        <translation>一条阿伦偏差曲线</translation>
    </message>
    <message>
        <source>Angle random walk N</source>
        <translation>角度随机游走 N</translation>
    </message>
    <message>
        <source>deg/√h</source>
        <translation>°/√h</translation>
    </message>
    <message>
        <source>A file (tau_s,dev rows in deg/s, e.g. imualign adev --csv)</source>
        <translation>一个文件（每行 tau_s,dev，单位 °/s，例如 imualign adev --csv 的输出）</translation>
    </message>
    <message>
        <source>curve file</source>
        <translation>曲线文件</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>noise limit</source>
        <translation>噪声限值</translation>
    </message>
    <message>
        <source>ω sin(Ψ_T) / k</source>
        <translation>ω sin(Ψ_T) / k</translation>
    </message>
    <message>
        <source>white noise density</source>
        <translation>白噪声密度</translation>
    </message>
    <message>
        <source>N / 60</source>
        <translation>N / 60</translation>
    </message>
    <message>
        <source>Allan curve</source>
        <translation>阿伦曲线</translation>
    </message>
    <message>
        <source>averaging time</source>
        <translation>平均时间</translation>
    </message>
    <message>
        <source>whole revolutions</source>
        <translation>整圈</translation>
    </message>
    <message>
        <source>rounded up</source>
        <translation>向上取整</translation>
    </message>
    <message>
        <source>rate at which the floor meets it</source>
        <translation>底值达到该限值时的角速率</translation>
    </message>
    <message>
        <source>k floor / sin(Ψ_T)</source>
        <translation>k · 底值 / sin(Ψ_T)</translation>
    </message>
    <message>
        <source>Allan deviation curve</source>
        <translation>阿伦偏差曲线</translation>
    </message>
    <message>
        <source>Curves (*.csv *.txt);;All files (*)</source>
        <translation>曲线文件 (*.csv *.txt);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Curve file: required (choose a file or a built-in curve)</source>
        <translation>曲线文件：必填（选择一个文件或内置曲线）</translation>
    </message>
    <message>
        <source>Curve file: cannot open &apos;%1&apos;</source>
        <translation>曲线文件：无法打开“%1”</translation>
    </message>
    <message>
        <source>Averaging time —</source>
        <translation>平均时间 —</translation>
    </message>
    <message>
        <source>No result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>&apos;%1&apos; must be &lt; 90</source>
        <translation>“%1”必须 &lt; 90</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>无结果：请更正标红的字段。</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>无结果：%1</translation>
    </message>
    <message>
        <source>%1 deg/s = %2 deg/h</source>
        <translation>%1 °/s = %2 °/h</translation>
    </message>
    <message>
        <source>%1 deg/s/√Hz</source>
        <translation>%1 °/s/√Hz</translation>
    </message>
    <message>
        <source>((N/60) / limit)²</source>
        <translation>((N/60) / 限值)²</translation>
    </message>
    <message>
        <source>white noise</source>
        <translation>白噪声</translation>
    </message>
    <message>
        <source>N %1 deg/√h</source>
        <translation>N %1 °/√h</translation>
    </message>
    <message>
        <source>%1 points, floor %2 deg/s at %3 s</source>
        <translation>%1 个点，底值 %2 °/s，位于 %3 s</translation>
    </message>
    <message>
        <source>curve already below the limit</source>
        <translation>曲线已低于限值</translation>
    </message>
    <message>
        <source>log-log crossing</source>
        <translation>双对数坐标中的交点</translation>
    </message>
    <message>
        <source>model curve</source>
        <translation>模型曲线</translation>
    </message>
    <message>
        <source>limit %1 deg/h</source>
        <translation>限值 %1 °/h</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 s (%2 rev at %3 deg/s)</source>
        <translation>%1 秒（%3 °/s 下 %2 圈）</translation>
    </message>
    <message>
        <source>Average %1 s</source>
        <translation>平均 %1 秒</translation>
    </message>
    <message>
        <source>Noise below %1 deg/h after averaging %2 s (%3 s in whole table revolutions).</source>
        <translation>平均 %2 秒后噪声低于 %1 °/h（按转台整圈计为 %3 秒）。</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>%1 deg/s</source>
        <translation>%1 °/s</translation>
    </message>
    <message>
        <source>No averaging time meets the limit</source>
        <translation>没有满足限值的平均时间</translation>
    </message>
    <message>
        <source>no averaging time meets the limit: the curve&apos;s floor %1 deg/s is above %2 deg/s</source>
        <translation>没有满足限值的平均时间：曲线底值 %1 °/s 高于 %2 °/s</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ProfilePage</name>
    <message>
        <source>Calibration profile</source>
        <translation>校准配置</translation>
    </message>
    <message>
        <source>Built-in: %1</source>
        <translation>内置：%1</translation>
    </message>
    <message>
        <source>Open file…</source>
        <translation>打开文件…</translation>
    </message>
    <message>
        <source>Plan: what the run does, in order</source>
        <translation>计划：测试按顺序执行的内容</translation>
    </message>
    <message>
        <source>#</source>
        <translation>序号</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>阶段</translation>
    </message>
    <message>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>Rate °/s</source>
        <translation>角速率 °/s</translation>
    </message>
    <message>
        <source>Accel °/s²</source>
        <translation>加速度 °/s²</translation>
    </message>
    <message>
        <source>Settle</source>
        <translation>稳定</translation>
    </message>
    <message>
        <source>Averaging</source>
        <translation>平均</translation>
    </message>
    <message>
        <source>Settle criteria: ± tolerance, time within it, timeout from the rate command</source>
        <translation>稳定判据：± 容差、保持时间、从角速率指令起的超时</translation>
    </message>
    <message>
        <source>Capture and averaging</source>
        <translation>采集与平均</translation>
    </message>
    <message>
        <source>Limits a unit is judged against</source>
        <translation>判定被测件所依据的限值</translation>
    </message>
    <message>
        <source>Use for runs</source>
        <translation>用于测试</translation>
    </message>
    <message>
        <source>Open a calibration profile</source>
        <translation>打开校准配置</translation>
    </message>
    <message>
        <source>Profiles (*.json);;All files (*)</source>
        <translation>配置文件 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>File: %1</source>
        <translation>文件：%1</translation>
    </message>
    <message>
        <source>the station file cannot be read: %1</source>
        <translation>无法读取测试台文件：%1</translation>
    </message>
    <message>
        <source>%1  ·  “%2” version %3  ·  SHA-256 %4…</source>
        <translation>%1  ·  “%2” 版本 %3  ·  SHA-256 %4…</translation>
    </message>
    <message>
        <source>  ·  product %1, part number %2</source>
        <translation>  ·  产品 %1，料号 %2</translation>
    </message>
    <message>
        <source>“%1”</source>
        <translation>“%1”</translation>
    </message>
    <message>
        <source>✓  Valid for station %1</source>
        <translation>✓  适用于测试台 %1</translation>
    </message>
    <message>
        <source>Every rate is within the table&apos;s and the IMU&apos;s range, every acceleration within the table&apos;s, every axis can be mounted and every settle timeout covers its ramp.</source>
        <translation>每个角速率都在转台和 IMU 的范围内，每个加速度都在转台的范围内，每个轴都可以安装，每个稳定超时都涵盖其加速过程。</translation>
    </message>
    <message>
        <source>✗  The profile cannot be read</source>
        <translation>✗  无法读取该配置</translation>
    </message>
    <message numerus="yes">
        <source>✗  Cannot run on station %1: %n problem(s)</source>
        <translation>
            <numerusform>✗  无法在测试台 %1 上运行：%n 个问题</numerusform>
        </translation>
    </message>
    <message>
        <source>static</source>
        <translation>静态</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>at rest</source>
        <translation>静止</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>⟳  Operator prompt: mount the fixture with %1 up, along the table axis</source>
        <translation>⟳  操作员提示：安装工装，使 %1 朝上沿转台轴线</translation>
    </message>
    <message>
        <source>±%1 °/s, %2 s, %3 s</source>
        <translation>±%1 °/s，%2 s，%3 s</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>calibrate</source>
        <translation>标定</translation>
    </message>
    <message>
        <source>verify</source>
        <translation>验证</translation>
    </message>
    <message>
        <source>Static capture</source>
        <translation>静态采集</translation>
    </message>
    <message>
        <source>Windows</source>
        <translation>窗口</translation>
    </message>
    <message>
        <source>fixed, %1 s per window</source>
        <translation>固定，每个窗口 %1 秒</translation>
    </message>
    <message>
        <source>auto, from the Allan deviation</source>
        <translation>自动，根据阿伦偏差</translation>
    </message>
    <message>
        <source>Accuracy goal Ψ_T</source>
        <translation>精度目标 Ψ_T</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Noise ratio k</source>
        <translation>噪声比 k</translation>
    </message>
    <message>
        <source>Window bounds</source>
        <translation>窗口范围</translation>
    </message>
    <message>
        <source>%1 s … %2 s</source>
        <translation>%1 秒 … %2 秒</translation>
    </message>
    <message>
        <source>Whole revolutions</source>
        <translation>整圈</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Motion default</source>
        <translation>默认运动参数</translation>
    </message>
    <message>
        <source>%1 °/s², ±%2 °/s for %3 s</source>
        <translation>%1 °/s²，±%2 °/s 保持 %3 秒</translation>
    </message>
    <message>
        <source>Limits version</source>
        <translation>限值版本</translation>
    </message>
    <message>
        <source>Residual misalignment</source>
        <translation>残余失准角</translation>
    </message>
    <message>
        <source>≤ %1°</source>
        <translation>≤ %1°</translation>
    </message>
    <message>
        <source>Residual scale error</source>
        <translation>残余标度因数误差</translation>
    </message>
    <message>
        <source>≤ %1 ppm</source>
        <translation>≤ %1 ppm</translation>
    </message>
    <message>
        <source>Angle uncertainty (1σ)</source>
        <translation>角度不确定度 (1σ)</translation>
    </message>
    <message>
        <source>Dropped frames</source>
        <translation>丢失的数据帧</translation>
    </message>
    <message>
        <source>≤ %1 %</source>
        <translation>≤ %1 %</translation>
    </message>
    <message>
        <source>Raw misalignment</source>
        <translation>原始失准角</translation>
    </message>
    <message>
        <source>Raw scale error</source>
        <translation>原始标度因数误差</translation>
    </message>
    <message>
        <source>This profile is used for runs.</source>
        <translation>此配置用于测试。</translation>
    </message>
    <message>
        <source>This profile is set for runs but cannot run on this station: the operator&apos;s START will refuse it.</source>
        <translation>此配置已设为测试所用，但无法在本测试台上运行：操作员按“开始”时将被拒绝。</translation>
    </message>
    <message>
        <source>Fix the problems above to use this profile for runs (now: %1).</source>
        <translation>请修复上述问题后再将此配置用于测试（当前：%1）。</translation>
    </message>
    <message>
        <source>Runs use %1.</source>
        <translation>测试使用 %1。</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>已拒绝：%1</translation>
    </message>
    <message>
        <source>Not changed: %1</source>
        <translation>未更改：%1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::RequirementForm</name>
    <message>
        <source>Psi_%1</source>
        <translation>Psi_%1</translation>
    </message>
    <message>
        <source>phi_%1%2</source>
        <translation>phi_%1%2</translation>
    </message>
    <message>
        <source>no limit</source>
        <translation>无限制</translation>
    </message>
    <message>
        <source>Allowable misalignment for a maneuver</source>
        <translation>机动允许的失准角</translation>
    </message>
    <message>
        <source>Article eq. 5-13, Example 2: an antenna platform turns 30 deg in heading; the y and z gyros must keep their angle errors within 1 deg.</source>
        <translation>文章式 5–13，示例 2：天线平台航向转动 30°；y 和 z 陀螺的角度误差须保持在 1° 以内。</translation>
    </message>
    <message>
        <source>Load Example 2</source>
        <translation>载入示例 2</translation>
    </message>
    <message>
        <source>Maneuver</source>
        <translation>机动</translation>
    </message>
    <message>
        <source>Rotation about global %1, θ%1ω</source>
        <translation>绕全局 %1 旋转，θ%1ω</translation>
    </message>
    <message>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <source>Allowed angle error</source>
        <translation>允许的角度误差</translation>
    </message>
    <message>
        <source>Gyros with a requirement:</source>
        <translation>有要求的陀螺：</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>陀螺 %1</translation>
    </message>
    <message>
        <source>Allowed error of gyro %1, e%1</source>
        <translation>陀螺 %1 的允许误差 e%1</translation>
    </message>
    <message>
        <source>Check a unit</source>
        <translation>核算一个被测件</translation>
    </message>
    <message>
        <source>Predict the angle error of these misalignment angles (eq. 16, 31)</source>
        <translation>预测这些失准角造成的角度误差（式 16、31）</translation>
    </message>
    <message>
        <source>toward %1</source>
        <translation>朝 %1</translation>
    </message>
    <message>
        <source>Diagonal: on-axis Ψ_i; off it: φ_ij, gyro i toward axis j.</source>
        <translation>对角线：轴上的 Ψ_i；非对角线：φ_ij，陀螺 i 朝向轴 j。</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Largest angle of each term alone, in deg: Ψ_i on-axis, φ_ij gyro i toward axis j; &quot;all at once&quot;: every term of the gyro together, worst-case signs.</source>
        <translation>每一项单独时的最大角度（°）：Ψ_i 为轴上项，φ_ij 为陀螺 i 朝向轴 j；“全部同时”：该陀螺所有项一起，取最不利的符号。</translation>
    </message>
    <message>
        <source>max error</source>
        <translation>最大误差</translation>
    </message>
    <message>
        <source>about X</source>
        <translation>绕 X</translation>
    </message>
    <message>
        <source>about Y</source>
        <translation>绕 Y</translation>
    </message>
    <message>
        <source>about Z</source>
        <translation>绕 Z</translation>
    </message>
    <message>
        <source>all at once</source>
        <translation>全部同时</translation>
    </message>
    <message>
        <source>gyro X</source>
        <translation>陀螺 X</translation>
    </message>
    <message>
        <source>gyro Y</source>
        <translation>陀螺 Y</translation>
    </message>
    <message>
        <source>gyro Z</source>
        <translation>陀螺 Z</translation>
    </message>
    <message>
        <source>&quot;no limit&quot;: the maneuver cannot push that term&apos;s error past the allowed error (no rotation about that axis, or an allowed error larger than the rotation).</source>
        <translation>“无限制”：该机动不会使这一项的误差超过允许误差（没有绕该轴的旋转，或允许误差大于旋转角）。</translation>
    </message>
    <message>
        <source>PREDICTED ANGLE ERROR θG − θω (EQ. 31)</source>
        <translation>预测角度误差 θG − θω（式 31）</translation>
    </message>
    <message>
        <source>Requirement —</source>
        <translation>要求 —</translation>
    </message>
    <message>
        <source>Gyros with a requirement: choose at least one gyro</source>
        <translation>有要求的陀螺：请至少选择一个陀螺</translation>
    </message>
    <message>
        <source>No result: correct the field marked in red.</source>
        <translation>无结果：请更正标红的字段。</translation>
    </message>
    <message>
        <source>No result: %1</source>
        <translation>无结果：%1</translation>
    </message>
    <message>
        <source>(no requirement)</source>
        <translation>（无要求）</translation>
    </message>
    <message>
        <source>Angle %1 (gyro %2 %3): %4</source>
        <translation>角度 %1（陀螺 %2 %3）：%4</translation>
    </message>
    <message>
        <source>on-axis</source>
        <translation>轴上</translation>
    </message>
    <message>
        <source>gyro %1 %2 deg  %3</source>
        <translation>陀螺 %1 %2°  %3</translation>
    </message>
    <message>
        <source>EXCEEDS the allowed %1 deg</source>
        <translation>超出允许的 %1°</translation>
    </message>
    <message>
        <source>within the allowed %1 deg</source>
        <translation>在允许的 %1° 以内</translation>
    </message>
    <message>
        <source>Misalignment ≤ %1 deg</source>
        <translation>失准角 ≤ %1°</translation>
    </message>
    <message>
        <source>governing requirement: %1 deg (%2)</source>
        <translation>起决定作用的要求：%1°（%2）</translation>
    </message>
    <message>
        <source>The smallest single-term limit over the gyros with a requirement.</source>
        <translation>在有要求的陀螺中，单项限值的最小值。</translation>
    </message>
    <message>
        <source>No limit</source>
        <translation>无限制</translation>
    </message>
    <message>
        <source>governing requirement: none</source>
        <translation>起决定作用的要求：无</translation>
    </message>
    <message>
        <source>This maneuver cannot exceed the allowed errors.</source>
        <translation>该机动不会超出允许误差。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ResultTile</name>
    <message>
        <source>Misalignment (deg)</source>
        <translation>失准角（°）</translation>
    </message>
    <message>
        <source>NO RESULT</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>→ Test again</source>
        <translation>→ 重新测试</translation>
    </message>
    <message>
        <source>→ Reject bin</source>
        <translation>→ 不合格品箱</translation>
    </message>
    <message numerus="yes">
        <source>All %n reasons…</source>
        <translation>
            <numerusform>全部 %n 条原因…</numerusform>
        </translation>
    </message>
    <message>
        <source>From the previous batch: the serials changed</source>
        <translation>来自上一批：序列号已更改</translation>
    </message>
    <message>
        <source>Slot %1 · %2</source>
        <translation>槽位 %1 · %2</translation>
    </message>
    <message>
        <source>Why %1 (slot %2) did not pass:</source>
        <translation>%1（槽位 %2）未通过的原因：</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Slot %1  ·  </source>
        <translation>槽位 %1  ·  </translation>
    </message>
</context>
<context>
    <name>imualign::ui::RunDetailsPanel</name>
    <message>
        <source>No alignment was computed for this unit: the run stopped before its matrix existed.</source>
        <translation>未计算该被测件的对准：测试在其矩阵得出之前就已停止。</translation>
    </message>
    <message>
        <source>M  (± standard uncertainty)</source>
        <translation>M （± 标准不确定度）</translation>
    </message>
    <message>
        <source>M⁻¹  (applied by the host)</source>
        <translation>M⁻¹ （由主机应用）</translation>
    </message>
    <message>
        <source>Misalignment (deg, gyro toward axis) and scale error</source>
        <translation>失准角（°，陀螺朝向坐标轴）和标度因数误差</translation>
    </message>
    <message>
        <source>toward x</source>
        <translation>朝 x</translation>
    </message>
    <message>
        <source>toward y</source>
        <translation>朝 y</translation>
    </message>
    <message>
        <source>toward z</source>
        <translation>朝 z</translation>
    </message>
    <message>
        <source>scale (ppm)</source>
        <translation>标度 (ppm)</translation>
    </message>
    <message>
        <source>gyro x</source>
        <translation>陀螺 x</translation>
    </message>
    <message>
        <source>gyro y</source>
        <translation>陀螺 y</translation>
    </message>
    <message>
        <source>gyro z</source>
        <translation>陀螺 z</translation>
    </message>
    <message>
        <source>Verification with M⁻¹ applied</source>
        <translation>应用 M⁻¹ 后的验证</translation>
    </message>
    <message>
        <source>Rotation</source>
        <translation>旋转</translation>
    </message>
    <message>
        <source>Rate
(deg/s)</source>
        <translation>角速率
(°/s)</translation>
    </message>
    <message>
        <source>Residual
(deg)</source>
        <translation>残差
(°)</translation>
    </message>
    <message>
        <source>Limit
(deg)</source>
        <translation>限值
(°)</translation>
    </message>
    <message>
        <source>Scale
(ppm)</source>
        <translation>标度
(ppm)</translation>
    </message>
    <message>
        <source>Limit
(ppm)</source>
        <translation>限值
(ppm)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>被测件</translation>
    </message>
    <message>
        <source>#</source>
        <translation>序号</translation>
    </message>
    <message>
        <source>Step</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>开始 (s)</translation>
    </message>
    <message>
        <source>Settle (s)</source>
        <translation>稳定 (s)</translation>
    </message>
    <message>
        <source>Averaging (s)</source>
        <translation>平均 (s)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>采样数</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>Select a run to see its units, matrices and steps.</source>
        <translation>请选择一次测试以查看其被测件、矩阵和步骤。</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>测试 %1</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>开始时间</translation>
    </message>
    <message>
        <source> UTC</source>
        <translation> UTC</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>Ended</source>
        <translation>结束时间</translation>
    </message>
    <message>
        <source>still running</source>
        <translation>仍在进行</translation>
    </message>
    <message>
        <source>Fixture</source>
        <translation>工装</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>测试配置</translation>
    </message>
    <message>
        <source>Uuid</source>
        <translation>UUID</translation>
    </message>
    <message>
        <source>Software</source>
        <translation>软件</translation>
    </message>
    <message>
        <source>SIMULATED STATION (seed %1): this run comes from the simulator; it is not a calibration of physical hardware.</source>
        <translation>仿真测试台（种子 %1）：本次测试来自仿真器，并非对实物硬件的校准。</translation>
    </message>
    <message>
        <source>%1  ·  slot %2</source>
        <translation>%1  ·  槽位 %2</translation>
    </message>
    <message>
        <source>Within every limit of the profile.</source>
        <translation>满足测试配置的所有限值。</translation>
    </message>
    <message>
        <source>The run is still running: this unit has no result yet.</source>
        <translation>测试仍在进行：该被测件尚无结果。</translation>
    </message>
    <message>
        <source>The run ended before this unit had a result.</source>
        <translation>测试在该被测件得出结果之前结束。</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>绕 %1</translation>
    </message>
    <message>
        <source>n/a</source>
        <translation>不适用</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>No verification windows are stored for this unit.</source>
        <translation>该被测件没有保存验证窗口。</translation>
    </message>
    <message>
        <source>Limits not available: %1.</source>
        <translation>限值不可用：%1。</translation>
    </message>
    <message>
        <source>Limits of profile %1 %2 (limits version %3).</source>
        <translation>测试配置 %1 %2 的限值（限值版本 %3）。</translation>
    </message>
    <message>
        <source>Stored worst residual: %1 deg, %2 ppm.</source>
        <translation>保存的最大残差：%1°，%2 ppm。</translation>
    </message>
    <message>
        <source>done</source>
        <translation>完成</translation>
    </message>
    <message>
        <source>in progress</source>
        <translation>进行中</translation>
    </message>
</context>
<context>
    <name>imualign::ui::RunListModel</name>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>ERROR</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>PENDING</source>
        <translation>待定</translation>
    </message>
    <message>
        <source>running</source>
        <translation>进行中</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>未通过</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1 pass</source>
        <translation>%1 合格</translation>
    </message>
    <message>
        <source>%1 fail</source>
        <translation>%1 不合格</translation>
    </message>
    <message>
        <source>%1 error</source>
        <translation>%1 错误</translation>
    </message>
    <message>
        <source>%1 pending</source>
        <translation>%1 待定</translation>
    </message>
    <message>
        <source>%1 · sim</source>
        <translation>%1 · 仿真</translation>
    </message>
    <message>
        <source> UTC</source>
        <translation> UTC</translation>
    </message>
    <message>
        <source>Simulated station (seed %1): not a calibration of physical hardware</source>
        <translation>仿真测试台（种子 %1）：并非对实物硬件的校准</translation>
    </message>
    <message>
        <source>The unit the serial filter names; the run: %1 pass, %2 fail, %3 error, %4 pending</source>
        <translation>序列号筛选所指的被测件；该测试：%1 合格，%2 不合格，%3 错误，%4 待定</translation>
    </message>
    <message>
        <source>Started (UTC)</source>
        <translation>开始时间 (UTC)</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>测试</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>Fixture</source>
        <translation>工装</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>被测件</translation>
    </message>
    <message>
        <source>Verdicts</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SerialFields</name>
    <message>
        <source>Slot %1</source>
        <translation>槽位 %1</translation>
    </message>
    <message>
        <source>scan serial number</source>
        <translation>扫描序列号</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SignInDialog</name>
    <message>
        <source>Engineer sign-in</source>
        <translation>工程师登录</translation>
    </message>
    <message>
        <source>Sign in as an engineer</source>
        <translation>以工程师身份登录</translation>
    </message>
    <message>
        <source>Engineers may change the station&apos;s settings and the profile for runs. Every change is recorded with your name.</source>
        <translation>工程师可以更改测试台的设置和测试所用的配置。每项更改都会连同您的姓名一起记录。</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>用户名</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>密码</translation>
    </message>
    <message>
        <source>Sign in</source>
        <translation>登录</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SoakPanel</name>
    <message>
        <source>Set point %1 of %2: %3 °C  ·  chamber %4 °C  ·  stable %5 of %6</source>
        <translation>设定点 %1/%2：%3 °C  ·  温箱 %4 °C  ·  已稳定 %5/%6</translation>
    </message>
    <message>
        <source>%1 left of %2 (the soak&apos;s timeout)</source>
        <translation>剩余 %1，共 %2（恒温超时）</translation>
    </message>
    <message>
        <source>the chamber air, %1 °C from the set point (band ± %2 °C)</source>
        <translation>温箱空气，偏离设定点 %1 °C（容差带 ± %2 °C）</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>槽位 %1</translation>
    </message>
    <message>
        <source>%1 at %2 °C changes %3 °C/min (limit %4)</source>
        <translation>%1 在 %2 °C，变化 %3 °C/min（限值 %4）</translation>
    </message>
    <message>
        <source>%1 at %2 °C: too few readings for a rate yet</source>
        <translation>%1 在 %2 °C：读数尚不足以计算变化率</translation>
    </message>
    <message>
        <source>Everything within the rule: holding for %1 of %2</source>
        <translation>全部满足规则：已保持 %1/%2</translation>
    </message>
    <message>
        <source>Holding the step: %1</source>
        <translation>阻滞本步：%1</translation>
    </message>
    <message>
        <source>%1 gave no temperature this time</source>
        <translation>%1 本次未给出温度</translation>
    </message>
    <message>
        <source>also %1</source>
        <translation>另有 %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::SoakPlot</name>
    <message>
        <source>time in the soak (min:s)  ·  °C</source>
        <translation>恒温时间（分:秒）  ·  °C</translation>
    </message>
    <message>
        <source>chamber air</source>
        <translation>温箱空气</translation>
    </message>
    <message>
        <source>set point ± %1 °C</source>
        <translation>设定点 ± %1 °C</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>槽位 %1</translation>
    </message>
</context>
<context>
    <name>imualign::ui::StationPage</name>
    <message>
        <source>Device settings</source>
        <translation>设备设置</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>还原</translation>
    </message>
    <message>
        <source>Save as…</source>
        <translation>另存为…</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>保存</translation>
    </message>
    <message>
        <source>Rate table (Modbus)</source>
        <translation>转台 (Modbus)</translation>
    </message>
    <message>
        <source>TCP (Ethernet)</source>
        <translation>TCP（以太网）</translation>
    </message>
    <message>
        <source>RTU (serial line)</source>
        <translation>RTU（串行线路）</translation>
    </message>
    <message>
        <source>none (N)</source>
        <translation>无 (N)</translation>
    </message>
    <message>
        <source>even (E)</source>
        <translation>偶校验 (E)</translation>
    </message>
    <message>
        <source>odd (O)</source>
        <translation>奇校验 (O)</translation>
    </message>
    <message>
        <source>A register map file (relative to the station file&apos;s folder), or “builtin” for the simulator&apos;s map</source>
        <translation>寄存器映射文件（相对于测试台文件所在的文件夹），或填“builtin”使用仿真器的映射</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose a register map file</source>
        <translation>选择寄存器映射文件</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>主机</translation>
    </message>
    <message>
        <source>TCP port</source>
        <translation>TCP 端口</translation>
    </message>
    <message>
        <source>Unit id</source>
        <translation>单元 ID</translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Parity</source>
        <translation>校验</translation>
    </message>
    <message>
        <source>Slave id</source>
        <translation>从站 ID</translation>
    </message>
    <message>
        <source>Response timeout (ms)</source>
        <translation>响应超时 (ms)</translation>
    </message>
    <message>
        <source>Byte timeout (ms)</source>
        <translation>字节超时 (ms)</translation>
    </message>
    <message>
        <source>Register map</source>
        <translation>寄存器映射</translation>
    </message>
    <message>
        <source>Fixture: IMU serial ports</source>
        <translation>工装：IMU 串口</translation>
    </message>
    <message>
        <source>Pick a port or type its path (a pseudo-terminal such as /dev/pts/7 is not listed).</source>
        <translation>选择一个端口或输入其路径（/dev/pts/7 这样的伪终端不会列出）。</translation>
    </message>
    <message>
        <source>Changes to save</source>
        <translation>待保存的更改</translation>
    </message>
    <message>
        <source>Register maps (*.json);;All files (*)</source>
        <translation>寄存器映射 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Save the station file as</source>
        <translation>测试台文件另存为</translation>
    </message>
    <message>
        <source>Station files (*.json)</source>
        <translation>测试台文件 (*.json)</translation>
    </message>
    <message>
        <source>station %1: cannot read: %2</source>
        <translation>测试台 %1：无法读取：%2</translation>
    </message>
    <message>
        <source>station %1: not a JSON object: %2</source>
        <translation>测试台 %1：不是 JSON 对象：%2</translation>
    </message>
    <message>
        <source>The built-in station: %1</source>
        <translation>内置测试台：%1</translation>
    </message>
    <message>
        <source>Station file %1</source>
        <translation>测试台文件 %1</translation>
    </message>
    <message>
        <source>The built-in station is read-only: “Save as…” writes your settings to a station file, which the station then uses (and remembers).</source>
        <translation>内置测试台为只读：“另存为…”会把您的设置写入一个测试台文件，之后测试台将使用（并记住）该文件。</translation>
    </message>
    <message>
        <source>Slot</source>
        <translation>槽位</translation>
    </message>
    <message>
        <source>Decoder</source>
        <translation>解码器</translation>
    </message>
    <message>
        <source>Slot %1</source>
        <translation>槽位 %1</translation>
    </message>
    <message>
        <source>binary frame</source>
        <translation>二进制帧</translation>
    </message>
    <message>
        <source>text lines</source>
        <translation>文本行</translation>
    </message>
    <message>
        <source>✓  The station loader accepts these settings (the same check as imualign run --station).</source>
        <translation>✓  测试台加载器接受这些设置（与 imualign run --station 的检查相同）。</translation>
    </message>
    <message>
        <source>✗  %1</source>
        <translation>✗  %1</translation>
    </message>
    <message>
        <source>No changes.</source>
        <translation>没有更改。</translation>
    </message>
    <message>
        <source>Not saved: the built-in station is read-only; use “Save as…”.</source>
        <translation>未保存：内置测试台为只读；请使用“另存为…”。</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <source>Nothing to save.</source>
        <translation>没有需要保存的内容。</translation>
    </message>
</context>
<context>
    <name>imualign::ui::StepList</name>
    <message>
        <source>Static capture (%L1 s)</source>
        <translation>静态采集（%L1 秒）</translation>
    </message>
    <message>
        <source>Compute M and M⁻¹, verify, judge</source>
        <translation>计算 M 和 M⁻¹，验证，判定</translation>
    </message>
    <message>
        <source>Stop the table, store the results</source>
        <translation>停止转台，保存结果</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ThermalModelPlot</name>
    <message>
        <source>temperature (°C)</source>
        <translation>温度（°C）</translation>
    </message>
    <message>
        <source>line: model; filled: fitted; open: held out; bars: U (k = 2)</source>
        <translation>线：模型；实心：参与拟合；空心：留出；误差棒：U（k = 2）</translation>
    </message>
</context>
<context>
    <name>imualign::ui::ThermalPage</name>
    <message>
        <source>Calibration over temperature</source>
        <translation>全温度范围标定</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>被测件</translation>
    </message>
    <message>
        <source>Bias against temperature (deg/s)</source>
        <translation>零偏随温度变化（°/s）</translation>
    </message>
    <message>
        <source>Scale error against temperature (ppm)</source>
        <translation>标度因数误差随温度变化（ppm）</translation>
    </message>
    <message>
        <source>Misalignment against temperature (deg)</source>
        <translation>失准角随温度变化（°）</translation>
    </message>
    <message>
        <source>slot %1 · %2</source>
        <translation>槽位 %1 · %2</translation>
    </message>
    <message>
        <source>No thermal run yet: the models of a run with a chamber show here when it ends.</source>
        <translation>尚无温度测试：带温箱的测试结束后，其模型显示在此处。</translation>
    </message>
    <message>
        <source>No thermal run yet</source>
        <translation>尚无温度测试</translation>
    </message>
    <message>
        <source>bias %1</source>
        <translation>零偏 %1</translation>
    </message>
    <message>
        <source>gyro %1</source>
        <translation>陀螺 %1</translation>
    </message>
    <message>
        <source>No estimate at any set point</source>
        <translation>所有设定点均无估计值</translation>
    </message>
    <message>
        <source>Model: order %1, fitted over %2 to %3 °C</source>
        <translation>模型：%1 阶，拟合范围 %2 至 %3 °C</translation>
    </message>
    <message>
        <source>No model: %1</source>
        <translation>无模型：%1</translation>
    </message>
    <message>
        <source>held out at %1 °C: largest |estimate − model| / u %2</source>
        <translation>留出点 %1 °C：最大 |估计值 − 模型| / u 为 %2</translation>
    </message>
    <message>
        <source>residual misalignment after compensation %1 deg</source>
        <translation>补偿后残余失准角 %1°</translation>
    </message>
    <message numerus="yes">
        <source>sensor disagrees with the chamber at %n set point(s)</source>
        <translation>
            <numerusform>传感器在 %n 个设定点与温箱不一致</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The IMU alignment station&apos;s window: the operator view, and the engineering view after an engineer signs in.</source>
        <translation>IMU 对准测试台的窗口：操作员界面，以及工程师登录后的工程界面。</translation>
    </message>
    <message>
        <source>Station configuration (default: the file an engineer last saved, else the built-in simulated station).</source>
        <translation>测试台配置（默认：工程师上次保存的文件，否则为内置的仿真测试台）。</translation>
    </message>
    <message>
        <source>Profile file, or a built-in profile: default, short (default: the one an engineer last chose, else default).</source>
        <translation>测试配置文件，或内置配置：default、short（默认：工程师上次选择的配置，否则为 default）。</translation>
    </message>
    <message>
        <source>Results database (default: the station&apos;s, else the user&apos;s data directory).</source>
        <translation>结果数据库（默认：测试台的数据库，否则位于用户的数据目录）。</translation>
    </message>
    <message>
        <source>Parent directory of the raw recordings.</source>
        <translation>原始记录的上级目录。</translation>
    </message>
    <message>
        <source>Operator name for the record (default: $USER).</source>
        <translation>记录中的操作员姓名（默认：$USER）。</translation>
    </message>
    <message>
        <source>Simulation seed.</source>
        <translation>仿真随机种子。</translation>
    </message>
    <message>
        <source>Pass an option to imualign-sim (repeatable).</source>
        <translation>向 imualign-sim 传递一个选项（可重复）。</translation>
    </message>
    <message>
        <source>Language of the texts, numbers and times: de, zh_CN, en (default: the system&apos;s; English when no translation is installed).</source>
        <translation>文本、数字和时间的语言：de、zh_CN、en（默认：系统语言；未安装翻译时为英语）。</translation>
    </message>
</context>
</TS>
