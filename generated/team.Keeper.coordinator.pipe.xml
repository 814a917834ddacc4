<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Keeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.Keeper.GKTask">
 <graphics><position x="2848.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.begin">
 <graphics><position x="3022.0" y="60.0"/></graphics>
 <name><value>Keeper.GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.plan.done">
 <graphics><position x="1568.0" y="5670.0"/></graphics>
 <name><value>Keeper.plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.end">
 <graphics><position x="2868.0" y="5450.0"/></graphics>
 <name><value>Keeper.GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.after.loop">
 <graphics><position x="2828.0" y="4460.0"/></graphics>
 <name><value>Keeper.GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.loop">
 <graphics><position x="2808.0" y="4130.0"/></graphics>
 <name><value>Keeper.GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="2888.0" y="280.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="1788.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKDefend">
 <graphics><position x="2975.0" y="500.0"/></graphics>
 <name><value>task.Keeper.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.begin">
 <graphics><position x="1528.0" y="500.0"/></graphics>
 <name><value>Keeper.GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.end">
 <graphics><position x="1768.0" y="3910.0"/></graphics>
 <name><value>Keeper.GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.GKSeeBall.held">
 <graphics><position x="1608.0" y="830.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="388.0" y="720.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.BallInterception">
 <graphics><position x="2768.0" y="1050.0"/></graphics>
 <name><value>task.Keeper.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.begin">
 <graphics><position x="1388.0" y="1050.0"/></graphics>
 <name><value>Keeper.BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.end">
 <graphics><position x="1848.0" y="3690.0"/></graphics>
 <name><value>Keeper.BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.loop">
 <graphics><position x="1608.0" y="3470.0"/></graphics>
 <name><value>Keeper.BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="1348.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1248.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="1678.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.LeaveGoal">
 <graphics><position x="328.0" y="1820.0"/></graphics>
 <name><value>task.Keeper.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.begin">
 <graphics><position x="2026.0" y="1820.0"/></graphics>
 <name><value>Keeper.LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.end">
 <graphics><position x="1408.0" y="3250.0"/></graphics>
 <name><value>Keeper.LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.loop">
 <graphics><position x="1488.0" y="3030.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="608.0" y="2150.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="1029.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="588.0" y="2370.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="853.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="848.0" y="2590.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="1468.0" y="2150.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="1950.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="2042.0" y="2700.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickBall.running">
 <graphics><position x="1524.0" y="2700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="1225.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="1803.0" y="2700.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CatchBall.running">
 <graphics><position x="1228.0" y="2700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="1628.0" y="2920.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="3077.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="2257.0" y="2370.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running">
 <graphics><position x="2238.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="1415.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="1308.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition">
 <graphics><position x="1789.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="1388.0" y="1820.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running">
 <graphics><position x="1639.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="328.0" y="2040.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="1542.0" y="2370.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="2130.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="148.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.GoTowardsTheBall">
 <graphics><position x="2622.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="2034.0" y="1600.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.GoTowardsTheBall.running">
 <graphics><position x="2292.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.CatchBall.running">
 <graphics><position x="2162.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInOffGoal.held">
 <graphics><position x="1753.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="528.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition_2">
 <graphics><position x="2507.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running_2">
 <graphics><position x="2686.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="2565.0" y="2370.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="667.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="308.0" y="830.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="548.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.Go2HomePosition.running">
 <graphics><position x="188.0" y="1050.0"/></graphics>
 <name><value>Keeper.GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.GKHasBall.held">
 <graphics><position x="3195.0" y="280.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.DistributeBall2Teammates">
 <graphics><position x="3163.0" y="500.0"/></graphics>
 <name><value>task.Keeper.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.begin">
 <graphics><position x="2668.0" y="500.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.end">
 <graphics><position x="2108.0" y="3030.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.KickBall.running">
 <graphics><position x="2748.0" y="830.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="168.0" y="4350.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="321.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKStop">
 <graphics><position x="208.0" y="4680.0"/></graphics>
 <name><value>task.Keeper.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.begin">
 <graphics><position x="2848.0" y="4680.0"/></graphics>
 <name><value>Keeper.GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.end">
 <graphics><position x="2888.0" y="5230.0"/></graphics>
 <name><value>Keeper.GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="248.0" y="4900.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.StopGK.running">
 <graphics><position x="2868.0" y="4900.0"/></graphics>
 <name><value>Keeper.GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="108.0" y="5120.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Keeper.GKTask.when.NOT_GKHasBall">
 <graphics><position x="2668.0" y="170.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKDefend">
 <graphics><position x="2888.0" y="390.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.GKSeeBall">
 <graphics><position x="1568.0" y="610.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.call.BallInterception">
 <graphics><position x="1608.0" y="940.0"/></graphics>
 <name><value>Keeper.GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInPenaltyArea">
 <graphics><position x="1764.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T0">
 <graphics><position x="1576.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.call.LeaveGoal">
 <graphics><position x="1671.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="1584.0" y="1930.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="608.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="608.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.GKClose2Ball">
 <graphics><position x="1898.0" y="1930.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T1">
 <graphics><position x="1852.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.KickBall">
 <graphics><position x="2078.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.KickBall">
 <graphics><position x="1347.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T2">
 <graphics><position x="966.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CatchBall">
 <graphics><position x="959.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall">
 <graphics><position x="1605.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall_2">
 <graphics><position x="1048.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.exit">
 <graphics><position x="1408.0" y="3140.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.again">
 <graphics><position x="1668.0" y="3140.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.finish">
 <graphics><position x="1428.0" y="3360.0"/></graphics>
 <name><value>Keeper.LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T1">
 <graphics><position x="2647.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine">
 <graphics><position x="2368.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="1328.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.Back">
 <graphics><position x="1248.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition">
 <graphics><position x="1308.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition">
 <graphics><position x="1228.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="1468.0" y="2260.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="1691.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInCloseGoal">
 <graphics><position x="1408.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.GoTowardsTheBall">
 <graphics><position x="2267.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1985.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.CatchBall">
 <graphics><position x="2574.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall">
 <graphics><position x="2198.0" y="2810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall_2">
 <graphics><position x="1870.0" y="2810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInOffGoal">
 <graphics><position x="2144.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition_2">
 <graphics><position x="1890.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="2194.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="2157.0" y="2260.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="2393.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.exit">
 <graphics><position x="1848.0" y="3580.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.again">
 <graphics><position x="1428.0" y="3580.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.finish">
 <graphics><position x="1848.0" y="3800.0"/></graphics>
 <name><value>Keeper.BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="308.0" y="610.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.start.Go2HomePosition">
 <graphics><position x="308.0" y="940.0"/></graphics>
 <name><value>Keeper.GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.stop.Go2HomePosition">
 <graphics><position x="188.0" y="1930.0"/></graphics>
 <name><value>Keeper.GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.finish">
 <graphics><position x="1868.0" y="4020.0"/></graphics>
 <name><value>Keeper.GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.when.GKHasBall">
 <graphics><position x="2940.0" y="170.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.DistributeBall2Teammates">
 <graphics><position x="3125.0" y="390.0"/></graphics>
 <name><value>Keeper.GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.start.KickBall">
 <graphics><position x="2668.0" y="610.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="2522.0" y="2810.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.finish">
 <graphics><position x="2948.0" y="3140.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.exit">
 <graphics><position x="2808.0" y="4240.0"/></graphics>
 <name><value>Keeper.GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.again">
 <graphics><position x="3017.0" y="4240.0"/></graphics>
 <name><value>Keeper.GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKStop">
 <graphics><position x="2828.0" y="4570.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.start.StopGK">
 <graphics><position x="2848.0" y="4790.0"/></graphics>
 <name><value>Keeper.GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.stop.StopGK">
 <graphics><position x="2848.0" y="5010.0"/></graphics>
 <name><value>Keeper.GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.finish">
 <graphics><position x="2868.0" y="5340.0"/></graphics>
 <name><value>Keeper.GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.finish">
 <graphics><position x="1568.0" y="5560.0"/></graphics>
 <name><value>Keeper.GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.NOT_GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3037.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3031.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKTask.when.NOT_GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1800.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1334.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1334.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="1105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="1105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1617.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1617.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="936.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="936.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1202.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1202.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="943.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="943.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="2181.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="2181.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="2013.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="2013.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="2345.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="2345.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="2673.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="2673.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="2634.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="2634.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="2518.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="2518.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="1825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="1825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="2483.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="2483.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="1445.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="1445.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="1445.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="1445.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="1345.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="1345.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="1345.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="1345.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="2680.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="2683.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to Keeper.GKTask.when.NOT_GKHasBall.held" source="Keeper.GKTask.when.NOT_GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2903.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2903.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.GKTask.when.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2680.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1345.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1345.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1345.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1345.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1405.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1405.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1445.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1445.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1445.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1445.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1445.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1445.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1825.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1825.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="2483.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="2483.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1825.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1825.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="2518.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="2518.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="2634.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="2634.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="2673.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="2673.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="2345.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="2345.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="2013.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="2013.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="2181.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="2181.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="964.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="964.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="943.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="943.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="1202.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="1202.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="936.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="936.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="1617.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="1617.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="1105.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="1105.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="1334.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="1334.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="1800.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="1803.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall.held to Keeper.GKTask.call.GKDefend" source="Keeper.GKTask.when.NOT_GKHasBall.held" target="Keeper.GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2903.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="2903.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="2903.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to task.Keeper.GKDefend" source="Keeper.GKTask.call.GKDefend" target="task.Keeper.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2906.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2990.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2990.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to Keeper.GKDefend.begin" source="Keeper.GKTask.call.GKDefend" target="Keeper.GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="2900.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="1543.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="1543.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1543.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1546.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="1583.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="403.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="403.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="1580.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKDefend.when.GKSeeBall.held" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1586.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="1605.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="1605.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="1623.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="1623.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKSeeBall" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="1580.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="403.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="403.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall.held to Keeper.GKDefend.call.BallInterception" source="Keeper.GKDefend.when.GKSeeBall.held" target="Keeper.GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="1623.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="1623.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to task.Keeper.BallInterception" source="Keeper.GKDefend.call.BallInterception" target="task.Keeper.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2783.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2783.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to Keeper.BallInterception.begin" source="Keeper.GKDefend.call.BallInterception" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="1620.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1403.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInPenaltyArea" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1400.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="1779.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="1779.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1263.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1263.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="926.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="926.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1192.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1192.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="933.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="933.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="954.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="954.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="520.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="520.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="1776.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="1779.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea.held" source="Keeper.BallInterception.when.BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1779.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1782.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1345.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1345.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1363.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1363.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="Keeper.BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1779.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1776.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="465.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="465.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="465.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="465.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="465.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="465.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="465.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="465.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="465.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="465.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="520.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="520.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="505.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="505.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="665.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="665.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="954.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="954.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="933.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="933.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="1192.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="1192.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="926.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="926.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="1263.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="1263.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T0" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1363.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1591.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1591.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0 to Keeper.BallInterception.LeaveOrStay.T0.taken" source="Keeper.BallInterception.LeaveOrStay.T0" target="Keeper.BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1591.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1591.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1693.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1693.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0.taken to Keeper.BallInterception.call.LeaveGoal" source="Keeper.BallInterception.LeaveOrStay.T0.taken" target="Keeper.BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1693.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1693.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1686.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1686.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to task.Keeper.LeaveGoal" source="Keeper.BallInterception.call.LeaveGoal" target="task.Keeper.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1683.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="343.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to Keeper.LeaveGoal.begin" source="Keeper.BallInterception.call.LeaveGoal" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1686.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1689.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2041.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2041.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2041.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2035.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1599.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1599.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1044.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1044.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="946.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="946.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="1212.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="1212.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="953.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="953.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="974.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="974.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1602.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1599.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1596.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="623.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="623.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1599.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1602.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="845.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="845.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="974.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="974.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="953.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="953.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1212.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1212.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="946.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="946.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="1044.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="1044.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held to Keeper.LeaveGoal.start.CloseTheShotAngle" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" target="Keeper.LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="623.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="623.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to action.Keeper.CloseTheShotAngle" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="603.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="603.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to Keeper.LeaveGoal.CloseTheShotAngle.running" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="Keeper.LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="868.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="868.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="action.Keeper.CloseTheShotAngle" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="603.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="603.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="620.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CloseTheShotAngle.running to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.LeaveGoal.CloseTheShotAngle.running" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="868.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="868.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="626.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="620.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="623.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="626.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1607.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1607.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1025.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1025.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="1324.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="1324.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="1085.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="1085.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="1500.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="623.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="620.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="869.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2041.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2041.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1913.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1913.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="863.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="445.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="445.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="526.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="526.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="1910.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="1913.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball.held" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1913.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1916.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1465.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1465.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1483.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1483.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1913.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1910.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="526.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="526.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="445.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="445.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="445.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="445.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="445.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="445.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="445.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="445.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="863.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T1" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1486.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1867.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1867.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1 to Keeper.LeaveGoal.KickOrCatch.T1.taken" source="Keeper.LeaveGoal.KickOrCatch.T1" target="Keeper.LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1867.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1867.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1965.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1965.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1.taken to Keeper.LeaveGoal.start.KickBall" source="Keeper.LeaveGoal.KickOrCatch.T1.taken" target="Keeper.LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1965.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1965.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="2093.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="2093.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to action.Keeper.KickBall" source="Keeper.LeaveGoal.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2093.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2096.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1687.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1687.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2054.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2057.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to Keeper.LeaveGoal.KickBall.running" source="Keeper.LeaveGoal.start.KickBall" target="Keeper.LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2093.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2090.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1637.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1637.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1539.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1539.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.LeaveGoal.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2054.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1368.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1362.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickBall.running to Keeper.LeaveGoal.stop.KickBall" source="Keeper.LeaveGoal.KickBall.running" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1539.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1539.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1362.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1362.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.KickBall" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1044.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1044.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="1511.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="1511.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1356.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1362.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.KickBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1362.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1362.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1465.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1465.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1512.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.KickBall" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1362.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1356.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="1511.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="1511.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="1044.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="1044.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T2" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="981.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="981.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2 to Keeper.LeaveGoal.KickOrCatch.T2.taken" source="Keeper.LeaveGoal.KickOrCatch.T2" target="Keeper.LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="981.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="981.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1240.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1240.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2.taken to Keeper.LeaveGoal.start.CatchBall" source="Keeper.LeaveGoal.KickOrCatch.T2.taken" target="Keeper.LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1240.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1240.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="974.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="974.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to action.Keeper.CatchBall" source="Keeper.LeaveGoal.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="974.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="977.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1647.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1647.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1815.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1818.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to Keeper.LeaveGoal.CatchBall.running" source="Keeper.LeaveGoal.start.CatchBall" target="Keeper.LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="974.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="971.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1627.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1627.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="1243.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="1243.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1818.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1815.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1623.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1246.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1617.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1637.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="1623.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="1620.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1620.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1617.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1285.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1285.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1506.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.GKHasBall" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1620.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1623.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1637.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1818.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1809.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1069.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall_2" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1240.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1063.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1044.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1038.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="985.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1057.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1063.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall_2" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1063.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1045.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1045.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1494.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1503.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1063.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1057.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="985.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="985.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="1038.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="1044.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.exit" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1503.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="1500.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="1426.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.loop.exit" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1640.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1420.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1423.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.LeaveGoal.end" source="Keeper.LeaveGoal.loop.exit" target="Keeper.LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="1423.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1420.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="1365.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="1365.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1640.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.again" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1503.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="1506.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="1677.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="1683.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.LeaveGoal.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1806.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1700.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1700.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1683.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1683.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to Keeper.LeaveGoal.begin" source="Keeper.LeaveGoal.loop.again" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1683.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1689.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="3000.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="3000.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="3000.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="3000.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="3000.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="3000.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="3000.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="3000.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="3000.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="3000.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="3000.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="3000.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="3000.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="3000.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="3000.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="3000.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="3000.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="3000.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="3000.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="3000.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="3000.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="3000.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="2047.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="2041.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to NOT_Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1683.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="1683.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="1700.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="1700.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="1806.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="1803.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.end to Keeper.LeaveGoal.finish" source="Keeper.LeaveGoal.end" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="1423.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="1440.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="1443.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.LeaveGoal to Keeper.LeaveGoal.finish" source="task.Keeper.LeaveGoal" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="343.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="495.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="495.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="536.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="536.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="485.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="485.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="485.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="485.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="485.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="485.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="485.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="485.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="1235.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="1235.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="905.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="905.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="905.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="905.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="1405.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="1405.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="1635.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="1635.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="1593.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="1593.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="1446.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="1443.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.finish to Keeper.BallInterception.loop" source="Keeper.LeaveGoal.finish" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="1443.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="1611.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T1" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1369.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2662.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2662.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1 to Keeper.BallInterception.LeaveOrStay.T1.taken" source="Keeper.BallInterception.LeaveOrStay.T1" target="Keeper.BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2662.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2662.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="3092.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="3092.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1.taken to Keeper.BallInterception.start.DefendOnGoalLine" source="Keeper.BallInterception.LeaveOrStay.T1.taken" target="Keeper.BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3092.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="3092.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2383.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2383.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2383.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2386.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2989.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2989.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="2892.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="2892.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="1585.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="1585.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="2149.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="2149.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="2114.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="2114.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="2272.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="2272.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to Keeper.BallInterception.DefendOnGoalLine.running" source="Keeper.BallInterception.start.DefendOnGoalLine" target="Keeper.BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2383.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2380.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2253.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2253.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2272.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2266.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1346.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running to Keeper.BallInterception.stop.DefendOnGoalLine" source="Keeper.BallInterception.DefendOnGoalLine.running" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2253.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2253.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2561.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2561.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="1325.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="1325.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="1325.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="1325.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="1325.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="1325.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="1529.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="1529.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="1340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1427.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1343.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1346.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2065.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2065.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2261.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2261.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2261.0" y="2750.0" curvePoint="false"/>
 <arcpath id="007" x="2882.0" y="2750.0" curvePoint="false"/>
 <arcpath id="008" x="2882.0" y="2802.0" curvePoint="false"/>
 <arcpath id="009" x="2882.0" y="2856.0" curvePoint="false"/>
 <arcpath id="010" x="2882.0" y="2860.0" curvePoint="false"/>
 <arcpath id="011" x="1973.0" y="2860.0" curvePoint="false"/>
 <arcpath id="012" x="1973.0" y="2912.0" curvePoint="false"/>
 <arcpath id="013" x="1973.0" y="2966.0" curvePoint="false"/>
 <arcpath id="014" x="1710.0" y="3022.0" curvePoint="false"/>
 <arcpath id="015" x="1710.0" y="3076.0" curvePoint="false"/>
 <arcpath id="016" x="1902.0" y="3132.0" curvePoint="false"/>
 <arcpath id="017" x="1902.0" y="3186.0" curvePoint="false"/>
 <arcpath id="018" x="1705.0" y="3242.0" curvePoint="false"/>
 <arcpath id="019" x="1705.0" y="3296.0" curvePoint="false"/>
 <arcpath id="020" x="1705.0" y="3352.0" curvePoint="false"/>
 <arcpath id="021" x="1705.0" y="3406.0" curvePoint="false"/>
 <arcpath id="022" x="1625.4" y="3462.0" curvePoint="false"/>
 <arcpath id="023" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1343.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1427.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.Back" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1363.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1357.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1263.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1263.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back to Keeper.BallInterception.LeaveOrStay.Back.taken" source="Keeper.BallInterception.LeaveOrStay.Back" target="Keeper.BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1263.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1263.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1323.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1323.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back.taken to Keeper.BallInterception.start.Go2HomePosition" source="Keeper.BallInterception.LeaveOrStay.Back.taken" target="Keeper.BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="1323.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1323.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="1323.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1320.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1409.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to Keeper.BallInterception.Go2HomePosition.running" source="Keeper.BallInterception.start.Go2HomePosition" target="Keeper.BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1323.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1326.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="1654.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="1654.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1403.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1240.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.BallInterception.Go2HomePosition.running" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1654.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1654.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="1246.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="343.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="1243.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.BallInterception.after.Go2HomePosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1246.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1804.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1804.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1243.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="1240.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="343.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition to Keeper.BallInterception.start.DefendOnGoalLine_2" source="Keeper.BallInterception.after.Go2HomePosition" target="Keeper.BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1804.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="1804.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="1483.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="1483.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1486.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2266.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2272.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to Keeper.BallInterception.DefendOnGoalLine.running_2" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="Keeper.BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1483.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="1557.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="1557.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2272.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2272.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1709.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1706.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_2 to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="Keeper.BallInterception.DefendOnGoalLine.running_2" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1557.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="1557.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="1703.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="1706.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1430.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1433.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="1703.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="1706.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1706.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1709.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2105.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2105.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2271.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2271.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2271.0" y="2754.0" curvePoint="false"/>
 <arcpath id="007" x="2892.0" y="2754.0" curvePoint="false"/>
 <arcpath id="008" x="2892.0" y="2802.0" curvePoint="false"/>
 <arcpath id="009" x="2892.0" y="2856.0" curvePoint="false"/>
 <arcpath id="010" x="2892.0" y="2864.0" curvePoint="false"/>
 <arcpath id="011" x="1983.0" y="2864.0" curvePoint="false"/>
 <arcpath id="012" x="1983.0" y="2912.0" curvePoint="false"/>
 <arcpath id="013" x="1983.0" y="2966.0" curvePoint="false"/>
 <arcpath id="014" x="1745.0" y="3022.0" curvePoint="false"/>
 <arcpath id="015" x="1745.0" y="3076.0" curvePoint="false"/>
 <arcpath id="016" x="1912.0" y="3132.0" curvePoint="false"/>
 <arcpath id="017" x="1912.0" y="3186.0" curvePoint="false"/>
 <arcpath id="018" x="1745.0" y="3242.0" curvePoint="false"/>
 <arcpath id="019" x="1745.0" y="3296.0" curvePoint="false"/>
 <arcpath id="020" x="1745.0" y="3352.0" curvePoint="false"/>
 <arcpath id="021" x="1745.0" y="3406.0" curvePoint="false"/>
 <arcpath id="022" x="1630.2" y="3462.0" curvePoint="false"/>
 <arcpath id="023" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1706.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="1703.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="1433.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="1430.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInCloseGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1394.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="1423.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="163.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="163.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="1420.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="1423.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal.held" source="Keeper.BallInterception.when.BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1426.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1625.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1625.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="2145.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="2145.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="Keeper.BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1423.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="1420.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="163.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="163.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal.held to Keeper.BallInterception.start.GoTowardsTheBall" source="Keeper.BallInterception.when.BallInCloseGoal.held" target="Keeper.BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2145.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="2145.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="2282.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="2282.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to action.Keeper.GoTowardsTheBall" source="Keeper.BallInterception.start.GoTowardsTheBall" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2282.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2279.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2049.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2049.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to Keeper.BallInterception.GoTowardsTheBall.running" source="Keeper.BallInterception.start.GoTowardsTheBall" target="Keeper.BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2282.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="2285.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2307.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2307.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.BallInterception.stop.GoTowardsTheBall" source="action.Keeper.GoTowardsTheBall" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2049.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2049.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="1997.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2000.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.GoTowardsTheBall.running to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.BallInterception.GoTowardsTheBall.running" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2307.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2307.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2003.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2000.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="863.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="405.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="405.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="405.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="405.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="516.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="516.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="1997.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="2000.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.BallInterception.after.GoTowardsTheBall" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2000.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="2003.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="2637.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="2637.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2000.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="1997.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="245.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="245.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="485.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="485.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="516.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="516.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="405.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="405.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="405.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="405.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="857.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="863.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.GoTowardsTheBall to Keeper.BallInterception.start.CatchBall" source="Keeper.BallInterception.after.GoTowardsTheBall" target="Keeper.BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2637.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="2637.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2589.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2589.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to action.Keeper.CatchBall" source="Keeper.BallInterception.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2589.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2586.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1405.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1405.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="1405.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="1405.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="1405.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="1405.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="1937.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="1937.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2065.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2065.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="1657.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="1657.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="1821.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="1818.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to Keeper.BallInterception.CatchBall.running" source="Keeper.BallInterception.start.CatchBall" target="Keeper.BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2589.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2592.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1645.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1645.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2177.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2177.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1818.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1827.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="2210.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="2213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2177.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2180.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2134.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2134.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2522.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2522.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2350.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2350.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="2350.0" y="2534.0" curvePoint="false"/>
 <arcpath id="009" x="1677.0" y="2534.0" curvePoint="false"/>
 <arcpath id="010" x="1677.0" y="2582.0" curvePoint="false"/>
 <arcpath id="011" x="1677.0" y="2636.0" curvePoint="false"/>
 <arcpath id="012" x="2029.0" y="2692.0" curvePoint="false"/>
 <arcpath id="013" x="2029.0" y="2746.0" curvePoint="false"/>
 <arcpath id="014" x="2216.0" y="2802.0" curvePoint="false"/>
 <arcpath id="015" x="2213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1643.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2216.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2213.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2213.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2210.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1680.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1680.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="1645.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="1645.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="1603.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="1603.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="1634.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="1634.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="1615.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.GKHasBall" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2213.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2216.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1643.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1818.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="1821.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="1879.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall_2" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2177.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2174.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2124.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2124.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="2512.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="2512.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="2340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="2340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="2340.0" y="2530.0" curvePoint="false"/>
 <arcpath id="009" x="1667.0" y="2530.0" curvePoint="false"/>
 <arcpath id="010" x="1667.0" y="2582.0" curvePoint="false"/>
 <arcpath id="011" x="1667.0" y="2636.0" curvePoint="false"/>
 <arcpath id="012" x="2019.0" y="2692.0" curvePoint="false"/>
 <arcpath id="013" x="2019.0" y="2746.0" curvePoint="false"/>
 <arcpath id="014" x="1891.0" y="2802.0" curvePoint="false"/>
 <arcpath id="015" x="1885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.BallInterception.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1044.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="1050.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="2009.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="2009.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="1885.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="1885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1885.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1885.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="1690.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="1690.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="1655.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="1655.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="1613.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="1613.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="1644.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="1644.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="1620.6" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1885.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="1885.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="2009.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="2009.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="1050.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="1044.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInOffGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="1406.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2159.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2159.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="543.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="543.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="2156.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="2159.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal.held" source="Keeper.BallInterception.when.BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2159.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2162.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="1545.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="1545.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="1768.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="1768.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to BallInOffGoal" source="Keeper.BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2159.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="2156.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="543.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="543.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal.held to Keeper.BallInterception.start.Go2HomePosition_2" source="Keeper.BallInterception.when.BallInOffGoal.held" target="Keeper.BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1768.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="1768.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="1905.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="1905.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition_2" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1905.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1902.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="1265.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="1265.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="1265.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="1265.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="1403.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to Keeper.BallInterception.Go2HomePosition.running_2" source="Keeper.BallInterception.start.Go2HomePosition_2" target="Keeper.BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1905.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="1908.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="2701.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="2701.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1409.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2206.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2209.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running_2 to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.BallInterception.Go2HomePosition.running_2" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2701.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="2701.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="2355.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="2355.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="2225.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="2225.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="2212.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="2209.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="349.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="2206.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="2209.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.BallInterception.after.Go2HomePosition_2" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2209.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2212.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="1865.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="1865.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2522.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2522.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2209.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2206.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="349.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition_2 to Keeper.BallInterception.start.DefendOnGoalLine_3" source="Keeper.BallInterception.after.Go2HomePosition_2" target="Keeper.BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2522.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="2522.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="2172.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="2172.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2172.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="2169.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2278.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2272.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to Keeper.BallInterception.DefendOnGoalLine.running_3" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="Keeper.BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2172.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="2175.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="2580.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="2580.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2272.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2278.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="2402.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="2408.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_3 to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="Keeper.BallInterception.DefendOnGoalLine.running_3" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2580.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="2580.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="2408.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="2408.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="682.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="682.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="2705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="2705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="2988.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="2988.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="3460.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="3460.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="3460.0" y="1662.0" curvePoint="false"/>
 <arcpath id="009" x="2765.0" y="1662.0" curvePoint="false"/>
 <arcpath id="010" x="2765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="2765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="3029.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="3029.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="2932.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="2932.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="2705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="2705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="2901.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="2901.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="2705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="2705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="2960.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="2960.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="2414.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="2408.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2408.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2408.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="2385.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="2385.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="2385.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="2385.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="2902.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="2902.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="2902.0" y="2868.0" curvePoint="false"/>
 <arcpath id="009" x="1993.0" y="2868.0" curvePoint="false"/>
 <arcpath id="010" x="1993.0" y="2912.0" curvePoint="false"/>
 <arcpath id="011" x="1993.0" y="2966.0" curvePoint="false"/>
 <arcpath id="012" x="1785.0" y="3022.0" curvePoint="false"/>
 <arcpath id="013" x="1785.0" y="3076.0" curvePoint="false"/>
 <arcpath id="014" x="1922.0" y="3132.0" curvePoint="false"/>
 <arcpath id="015" x="1922.0" y="3186.0" curvePoint="false"/>
 <arcpath id="016" x="1785.0" y="3242.0" curvePoint="false"/>
 <arcpath id="017" x="1785.0" y="3296.0" curvePoint="false"/>
 <arcpath id="018" x="1785.0" y="3352.0" curvePoint="false"/>
 <arcpath id="019" x="1785.0" y="3406.0" curvePoint="false"/>
 <arcpath id="020" x="1635.0" y="3462.0" curvePoint="false"/>
 <arcpath id="021" x="1623.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2408.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="2414.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="2960.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="2960.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="2705.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="2705.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="2901.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="2901.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="2705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="2705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="2932.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="2932.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="3029.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="3029.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="2765.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="2765.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="2765.0" y="1662.0" curvePoint="false"/>
 <arcpath id="017" x="3460.0" y="1662.0" curvePoint="false"/>
 <arcpath id="018" x="3460.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="3460.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="2988.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="2988.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="2705.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="2705.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="682.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="682.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.exit" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="1626.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="1860.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.loop.exit" source="Keeper.GKHasBall" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1646.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1942.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1942.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="1885.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="1885.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="1885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="1885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="1866.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="1863.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.BallInterception.end" source="Keeper.BallInterception.loop.exit" target="Keeper.BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="1863.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.GKHasBall" source="Keeper.BallInterception.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1866.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="1885.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="1885.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="1885.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="1885.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="1885.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="1885.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="1942.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="1942.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="1885.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="1885.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1646.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.again" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1623.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="1620.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="1443.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="1443.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallInterception.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1800.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="1185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="1185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="1185.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="1185.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="1437.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="1443.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to Keeper.BallInterception.begin" source="Keeper.BallInterception.loop.again" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1449.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="3500.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="3500.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="3500.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="3500.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="3500.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="3500.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="3500.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="3500.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="3500.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="3500.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="3500.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="3500.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="3500.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="3500.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="3500.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="3500.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="3500.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="3500.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="3500.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="3500.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="3500.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="3500.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="3500.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="3500.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="3500.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="3500.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="3500.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="3500.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="3500.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="3500.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="3500.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="3500.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="3500.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="3500.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="3500.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="3500.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="3500.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="3500.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="3500.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="3500.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="3500.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="3500.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="3500.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="3500.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="1412.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="1403.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to NOT_Keeper.GKHasBall" source="Keeper.BallInterception.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1443.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="1437.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="1185.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="1185.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="1185.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="1185.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="1185.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="1185.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="1185.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="1185.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="1185.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="1185.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="1800.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="1803.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.end to Keeper.BallInterception.finish" source="Keeper.BallInterception.end" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="1866.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="1863.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.BallInterception to Keeper.BallInterception.finish" source="task.Keeper.BallInterception" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2783.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="2783.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2765.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2765.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="2765.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="2765.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="2765.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="2765.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="2998.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="2998.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="3470.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="3470.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="3470.0" y="1666.0" curvePoint="false"/>
 <arcpath id="013" x="2775.0" y="1666.0" curvePoint="false"/>
 <arcpath id="014" x="2775.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="2775.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="3039.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="3039.0" y="1866.0" curvePoint="false"/>
 <arcpath id="018" x="2942.0" y="1922.0" curvePoint="false"/>
 <arcpath id="019" x="2942.0" y="1976.0" curvePoint="false"/>
 <arcpath id="020" x="2765.0" y="2032.0" curvePoint="false"/>
 <arcpath id="021" x="2765.0" y="2086.0" curvePoint="false"/>
 <arcpath id="022" x="2911.0" y="2142.0" curvePoint="false"/>
 <arcpath id="023" x="2911.0" y="2196.0" curvePoint="false"/>
 <arcpath id="024" x="2765.0" y="2252.0" curvePoint="false"/>
 <arcpath id="025" x="2765.0" y="2306.0" curvePoint="false"/>
 <arcpath id="026" x="2970.0" y="2362.0" curvePoint="false"/>
 <arcpath id="027" x="2970.0" y="2416.0" curvePoint="false"/>
 <arcpath id="028" x="2767.0" y="2472.0" curvePoint="false"/>
 <arcpath id="029" x="2767.0" y="2526.0" curvePoint="false"/>
 <arcpath id="030" x="2765.0" y="2582.0" curvePoint="false"/>
 <arcpath id="031" x="2765.0" y="2636.0" curvePoint="false"/>
 <arcpath id="032" x="2765.0" y="2692.0" curvePoint="false"/>
 <arcpath id="033" x="2765.0" y="2746.0" curvePoint="false"/>
 <arcpath id="034" x="2912.0" y="2802.0" curvePoint="false"/>
 <arcpath id="035" x="2912.0" y="2856.0" curvePoint="false"/>
 <arcpath id="036" x="2912.0" y="2872.0" curvePoint="false"/>
 <arcpath id="037" x="2003.0" y="2872.0" curvePoint="false"/>
 <arcpath id="038" x="2003.0" y="2912.0" curvePoint="false"/>
 <arcpath id="039" x="2003.0" y="2966.0" curvePoint="false"/>
 <arcpath id="040" x="1845.0" y="3022.0" curvePoint="false"/>
 <arcpath id="041" x="1845.0" y="3076.0" curvePoint="false"/>
 <arcpath id="042" x="1932.0" y="3132.0" curvePoint="false"/>
 <arcpath id="043" x="1932.0" y="3186.0" curvePoint="false"/>
 <arcpath id="044" x="1845.0" y="3242.0" curvePoint="false"/>
 <arcpath id="045" x="1845.0" y="3296.0" curvePoint="false"/>
 <arcpath id="046" x="1845.0" y="3352.0" curvePoint="false"/>
 <arcpath id="047" x="1845.0" y="3406.0" curvePoint="false"/>
 <arcpath id="048" x="1849.0" y="3462.0" curvePoint="false"/>
 <arcpath id="049" x="1849.0" y="3516.0" curvePoint="false"/>
 <arcpath id="050" x="1721.0" y="3572.0" curvePoint="false"/>
 <arcpath id="051" x="1721.0" y="3626.0" curvePoint="false"/>
 <arcpath id="052" x="1705.0" y="3682.0" curvePoint="false"/>
 <arcpath id="053" x="1705.0" y="3736.0" curvePoint="false"/>
 <arcpath id="054" x="1860.0" y="3792.0" curvePoint="false"/>
 <arcpath id="055" x="1863.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.finish to Keeper.GKDefend.end" source="Keeper.BallInterception.finish" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1863.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="1863.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="1786.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="1783.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.NOT_GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1543.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="1540.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="323.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall" source="NOT_Keeper.GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="563.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="563.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="326.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall.held" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="305.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="305.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="323.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="323.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to NOT_Keeper.GKSeeBall" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="563.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="563.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall.held to Keeper.GKDefend.start.Go2HomePosition" source="Keeper.GKDefend.when.NOT_GKSeeBall.held" target="Keeper.GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="323.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="323.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="323.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.GKDefend.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="326.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="1636.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="1636.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2131.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2131.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="831.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="831.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="565.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="565.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="565.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="565.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="565.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="565.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="565.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="565.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="1397.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="1403.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to Keeper.GKDefend.Go2HomePosition.running" source="Keeper.GKDefend.start.Go2HomePosition" target="Keeper.GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="323.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="320.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="203.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.GKDefend.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1403.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="1397.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="206.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.Go2HomePosition.running to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKDefend.Go2HomePosition.running" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="203.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="185.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="185.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="298.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="298.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="185.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="185.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="185.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="185.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="185.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="185.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="185.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="185.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="185.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="185.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="200.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="343.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="337.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="200.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="203.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKDefend.end" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="206.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="506.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="506.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="365.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="365.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="365.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="365.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="365.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="365.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="365.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="365.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="805.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="805.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="805.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="805.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="805.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="805.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="805.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="805.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="1245.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="1245.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="1245.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="1245.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="1245.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="1245.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="1245.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="1245.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="1245.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="1245.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="1711.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="1711.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="1505.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="1505.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="1505.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="1505.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="1780.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="1783.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="203.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="200.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="337.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="343.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.end to Keeper.GKDefend.finish" source="Keeper.GKDefend.end" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1783.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="1783.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="1880.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="1883.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKDefend to Keeper.GKDefend.finish" source="task.Keeper.GKDefend" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2990.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2990.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3035.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3035.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2905.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2905.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3129.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3129.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2905.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2905.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3009.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3009.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2905.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2905.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2905.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2905.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2905.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2905.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3008.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3008.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3480.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3480.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2905.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2905.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3049.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3049.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="2952.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="2952.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="2905.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="2905.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="2921.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="2921.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="2905.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="2905.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="2980.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="2980.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="2905.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="2905.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="2905.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="2905.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="2905.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="2905.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="2922.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="2922.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="2922.0" y="2876.0" curvePoint="false"/>
 <arcpath id="045" x="2013.0" y="2876.0" curvePoint="false"/>
 <arcpath id="046" x="2013.0" y="2912.0" curvePoint="false"/>
 <arcpath id="047" x="2013.0" y="2966.0" curvePoint="false"/>
 <arcpath id="048" x="2005.0" y="3022.0" curvePoint="false"/>
 <arcpath id="049" x="2005.0" y="3076.0" curvePoint="false"/>
 <arcpath id="050" x="2005.0" y="3132.0" curvePoint="false"/>
 <arcpath id="051" x="2005.0" y="3186.0" curvePoint="false"/>
 <arcpath id="052" x="2005.0" y="3242.0" curvePoint="false"/>
 <arcpath id="053" x="2005.0" y="3296.0" curvePoint="false"/>
 <arcpath id="054" x="2005.0" y="3352.0" curvePoint="false"/>
 <arcpath id="055" x="2005.0" y="3406.0" curvePoint="false"/>
 <arcpath id="056" x="2005.0" y="3462.0" curvePoint="false"/>
 <arcpath id="057" x="2005.0" y="3516.0" curvePoint="false"/>
 <arcpath id="058" x="2124.0" y="3572.0" curvePoint="false"/>
 <arcpath id="059" x="2124.0" y="3626.0" curvePoint="false"/>
 <arcpath id="060" x="2082.0" y="3682.0" curvePoint="false"/>
 <arcpath id="061" x="2082.0" y="3736.0" curvePoint="false"/>
 <arcpath id="062" x="2103.0" y="3792.0" curvePoint="false"/>
 <arcpath id="063" x="2103.0" y="3846.0" curvePoint="false"/>
 <arcpath id="064" x="2005.0" y="3902.0" curvePoint="false"/>
 <arcpath id="065" x="2005.0" y="3956.0" curvePoint="false"/>
 <arcpath id="066" x="1886.0" y="4012.0" curvePoint="false"/>
 <arcpath id="067" x="1883.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.finish to Keeper.GKTask.loop" source="Keeper.GKDefend.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1883.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="1883.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="2820.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3037.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3037.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2955.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2955.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.GKTask.when.GKHasBall" source="Keeper.GKHasBall" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1643.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1649.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2509.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2509.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="2241.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="2241.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="1745.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="1745.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="2370.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="2370.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="2542.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="2542.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="2605.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="2605.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="2881.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="2881.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="2605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="2605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="2912.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="2912.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="3009.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="3009.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="2745.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="2745.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="2745.0" y="1654.0" curvePoint="false"/>
 <arcpath id="025" x="3440.0" y="1654.0" curvePoint="false"/>
 <arcpath id="026" x="3440.0" y="1646.0" curvePoint="false"/>
 <arcpath id="027" x="3440.0" y="1592.0" curvePoint="false"/>
 <arcpath id="028" x="2968.0" y="1536.0" curvePoint="false"/>
 <arcpath id="029" x="2968.0" y="1482.0" curvePoint="false"/>
 <arcpath id="030" x="2605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="031" x="2605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="032" x="2605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="033" x="2605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="034" x="2605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="035" x="2605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="036" x="2605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="037" x="2605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="038" x="2705.0" y="986.0" curvePoint="false"/>
 <arcpath id="039" x="2705.0" y="932.0" curvePoint="false"/>
 <arcpath id="040" x="2705.0" y="876.0" curvePoint="false"/>
 <arcpath id="041" x="2705.0" y="822.0" curvePoint="false"/>
 <arcpath id="042" x="2705.0" y="766.0" curvePoint="false"/>
 <arcpath id="043" x="2705.0" y="712.0" curvePoint="false"/>
 <arcpath id="044" x="2445.0" y="656.0" curvePoint="false"/>
 <arcpath id="045" x="2445.0" y="602.0" curvePoint="false"/>
 <arcpath id="046" x="2445.0" y="546.0" curvePoint="false"/>
 <arcpath id="047" x="2445.0" y="492.0" curvePoint="false"/>
 <arcpath id="048" x="2445.0" y="436.0" curvePoint="false"/>
 <arcpath id="049" x="2445.0" y="382.0" curvePoint="false"/>
 <arcpath id="050" x="2445.0" y="326.0" curvePoint="false"/>
 <arcpath id="051" x="2445.0" y="272.0" curvePoint="false"/>
 <arcpath id="052" x="2952.0" y="216.0" curvePoint="false"/>
 <arcpath id="053" x="2955.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKTask.when.GKHasBall.held" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2955.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2958.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="3210.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="3210.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKHasBall" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2955.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2952.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2445.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2445.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="2445.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="2445.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="2445.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="2445.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="2445.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="2445.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="2705.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="2705.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="2705.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="2705.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="2705.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="2705.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="2605.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="2605.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="2605.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="2605.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="2605.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="2605.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="2605.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="2605.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="2968.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="2968.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="3440.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="3440.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="3440.0" y="1654.0" curvePoint="false"/>
 <arcpath id="029" x="2745.0" y="1654.0" curvePoint="false"/>
 <arcpath id="030" x="2745.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="2745.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="3009.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="3009.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="2912.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="2912.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="2605.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="2605.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="2881.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="2881.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="2605.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="2605.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="2542.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="2542.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="2370.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="2370.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="1745.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="1745.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="2241.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="2241.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="2509.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="2509.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="1649.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="1643.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall.held to Keeper.GKTask.call.DistributeBall2Teammates" source="Keeper.GKTask.when.GKHasBall.held" target="Keeper.GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3210.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="3210.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="3140.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="3140.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to task.Keeper.DistributeBall2Teammates" source="Keeper.GKTask.call.DistributeBall2Teammates" target="task.Keeper.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3140.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3143.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3178.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3178.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.begin" source="Keeper.GKTask.call.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3140.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="3137.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.begin to Keeper.DistributeBall2Teammates.start.KickBall" source="Keeper.DistributeBall2Teammates.begin" target="Keeper.DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2683.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2683.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2683.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to action.Keeper.KickBall" source="Keeper.DistributeBall2Teammates.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2680.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2625.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2625.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2625.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2625.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="2625.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="2625.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="2505.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="2505.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="2505.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="2505.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="2505.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="2505.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="2528.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="2528.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="2958.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="2958.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="3430.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="3430.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="3430.0" y="1650.0" curvePoint="false"/>
 <arcpath id="021" x="2735.0" y="1650.0" curvePoint="false"/>
 <arcpath id="022" x="2735.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2735.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="2999.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="2999.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="2902.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="2902.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="1705.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="1705.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="2494.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="2494.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="2144.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="2144.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="2532.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="2532.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="2360.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="2360.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="1697.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="1697.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="2060.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="2057.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to Keeper.DistributeBall2Teammates.KickBall.running" source="Keeper.DistributeBall2Teammates.start.KickBall" target="Keeper.DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2683.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2686.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2763.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2763.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2057.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="2060.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="2534.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="2537.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.KickBall.running to Keeper.DistributeBall2Teammates.stop.KickBall" source="Keeper.DistributeBall2Teammates.KickBall.running" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2763.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2763.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2745.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2745.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="2645.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="2645.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="2645.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="2645.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="2645.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="2645.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="2645.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="2645.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="2978.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="2978.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="3450.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="3450.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="3450.0" y="1658.0" curvePoint="false"/>
 <arcpath id="017" x="2755.0" y="1658.0" curvePoint="false"/>
 <arcpath id="018" x="2755.0" y="1702.0" curvePoint="false"/>
 <arcpath id="019" x="2755.0" y="1756.0" curvePoint="false"/>
 <arcpath id="020" x="3019.0" y="1812.0" curvePoint="false"/>
 <arcpath id="021" x="3019.0" y="1866.0" curvePoint="false"/>
 <arcpath id="022" x="2922.0" y="1922.0" curvePoint="false"/>
 <arcpath id="023" x="2922.0" y="1976.0" curvePoint="false"/>
 <arcpath id="024" x="2645.0" y="2032.0" curvePoint="false"/>
 <arcpath id="025" x="2645.0" y="2086.0" curvePoint="false"/>
 <arcpath id="026" x="2891.0" y="2142.0" curvePoint="false"/>
 <arcpath id="027" x="2891.0" y="2196.0" curvePoint="false"/>
 <arcpath id="028" x="2645.0" y="2252.0" curvePoint="false"/>
 <arcpath id="029" x="2645.0" y="2306.0" curvePoint="false"/>
 <arcpath id="030" x="2552.0" y="2362.0" curvePoint="false"/>
 <arcpath id="031" x="2552.0" y="2416.0" curvePoint="false"/>
 <arcpath id="032" x="2380.0" y="2472.0" curvePoint="false"/>
 <arcpath id="033" x="2380.0" y="2526.0" curvePoint="false"/>
 <arcpath id="034" x="1785.0" y="2582.0" curvePoint="false"/>
 <arcpath id="035" x="1785.0" y="2636.0" curvePoint="false"/>
 <arcpath id="036" x="2251.0" y="2692.0" curvePoint="false"/>
 <arcpath id="037" x="2251.0" y="2746.0" curvePoint="false"/>
 <arcpath id="038" x="2540.0" y="2802.0" curvePoint="false"/>
 <arcpath id="039" x="2537.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="NOT_Keeper.GKHasBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1803.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="1806.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="2534.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="2537.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to Keeper.DistributeBall2Teammates.end" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="Keeper.DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2537.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2540.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="2105.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="2105.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="2123.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="2123.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to NOT_Keeper.GKHasBall" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2537.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="2534.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="1806.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="1803.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.end to Keeper.DistributeBall2Teammates.finish" source="Keeper.DistributeBall2Teammates.end" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2123.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="2123.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="2960.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="2963.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.finish" source="task.Keeper.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3178.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3178.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3045.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3045.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="2945.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="2945.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3139.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3139.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="2945.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="2945.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3019.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3019.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="2945.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="2945.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="2945.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="2945.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="2945.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="2945.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3018.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3018.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3490.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3490.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="2945.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="2945.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3059.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3059.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="2962.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="2962.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="2945.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="2945.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="2945.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="2945.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="2945.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="2945.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="2990.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="2990.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="2945.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="2945.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="2945.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="2945.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="2945.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="2945.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="2945.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="2945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="2945.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="2945.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="2945.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="2945.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="2966.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="2963.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.finish to Keeper.GKTask.loop" source="Keeper.DistributeBall2Teammates.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2963.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="2963.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="2945.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="2945.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="2945.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="2945.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="2945.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="2945.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="2945.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="2945.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="2945.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="2945.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="2945.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="2945.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="2945.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="2945.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="2945.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="2945.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="2826.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="2823.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.exit" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="2820.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="2823.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameOver to Keeper.GKTask.loop.exit" source="Keeper.GameOver" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="183.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="183.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="2820.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="2823.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GKTask.after.loop" source="Keeper.GKTask.loop.exit" target="Keeper.GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="2825.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="2825.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="2843.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="2843.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GameOver" source="Keeper.GKTask.loop.exit" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="2820.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="183.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="183.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.again" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2823.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="2826.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="3029.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="3032.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GKTask.loop.again" source="NOT_Keeper.GameOver" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="336.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="336.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="3032.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="3032.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to Keeper.GKTask.begin" source="Keeper.GKTask.loop.again" target="Keeper.GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3032.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="3035.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="3510.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="3510.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="3510.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="3510.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="3510.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="3510.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="3510.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="3510.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="3510.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="3510.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="3510.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="3510.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="3510.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="3510.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="3510.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="3510.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="3510.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="3510.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="3510.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="3510.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="3510.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="3510.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="3510.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="3510.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="3510.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="3510.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="3510.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="3510.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="3510.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="3510.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="3510.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="3510.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="3510.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="3510.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="3510.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="3510.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="3510.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="3510.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="3510.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="3510.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="3510.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="3510.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="3510.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="3510.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="3510.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="3510.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="3510.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="3510.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="3510.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="3510.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="3510.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="3510.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="3510.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="3510.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="3510.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="3510.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="3510.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="3510.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="3510.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="3510.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="3510.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="3510.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="3510.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="3510.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="3510.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="3510.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="3510.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="3510.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="3510.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="3510.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="3510.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="3510.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="3510.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="3510.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="3043.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="3037.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to NOT_Keeper.GameOver" source="Keeper.GKTask.loop.again" target="NOT_Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3032.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="3032.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="336.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="336.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.after.loop to Keeper.GKTask.call.GKStop" source="Keeper.GKTask.after.loop" target="Keeper.GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="2843.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="2843.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="2843.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to task.Keeper.GKStop" source="Keeper.GKTask.call.GKStop" target="task.Keeper.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="2840.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="223.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="223.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to Keeper.GKStop.begin" source="Keeper.GKTask.call.GKStop" target="Keeper.GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2843.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="2846.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="2863.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.begin to Keeper.GKStop.start.StopGK" source="Keeper.GKStop.begin" target="Keeper.GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="2863.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="2863.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to action.Keeper.StopGK" source="Keeper.GKStop.start.StopGK" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="2860.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="263.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="263.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to Keeper.GKStop.StopGK.running" source="Keeper.GKStop.start.StopGK" target="Keeper.GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="2866.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="2883.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.StopGK to Keeper.GKStop.stop.StopGK" source="action.Keeper.StopGK" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="263.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="263.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="2860.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.StopGK.running to Keeper.GKStop.stop.StopGK" source="Keeper.GKStop.StopGK.running" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="2866.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStop.stop.StopGK" source="Keeper.GKStopped" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="2860.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="2863.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStop.end" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="2866.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="2885.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="2885.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="2903.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="2903.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStopped" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="2860.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="123.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.end to Keeper.GKStop.finish" source="Keeper.GKStop.end" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2903.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="2903.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="2886.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKStop to Keeper.GKStop.finish" source="task.Keeper.GKStop" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="223.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="223.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="205.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="205.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="205.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="205.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="205.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="205.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="265.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="265.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="205.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="205.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="2880.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="2883.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.finish to Keeper.GKTask.end" source="Keeper.GKStop.finish" target="Keeper.GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="2883.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="2883.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.end to Keeper.GKTask.finish" source="Keeper.GKTask.end" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2883.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="2883.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="1586.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKTask to Keeper.GKTask.finish" source="task.Keeper.GKTask" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2863.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="2863.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="65.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="65.0" y="216.0" curvePoint="false"/>
 <arcpath id="004" x="65.0" y="272.0" curvePoint="false"/>
 <arcpath id="005" x="65.0" y="326.0" curvePoint="false"/>
 <arcpath id="006" x="65.0" y="382.0" curvePoint="false"/>
 <arcpath id="007" x="65.0" y="436.0" curvePoint="false"/>
 <arcpath id="008" x="65.0" y="492.0" curvePoint="false"/>
 <arcpath id="009" x="65.0" y="546.0" curvePoint="false"/>
 <arcpath id="010" x="65.0" y="602.0" curvePoint="false"/>
 <arcpath id="011" x="65.0" y="656.0" curvePoint="false"/>
 <arcpath id="012" x="65.0" y="712.0" curvePoint="false"/>
 <arcpath id="013" x="65.0" y="766.0" curvePoint="false"/>
 <arcpath id="014" x="65.0" y="822.0" curvePoint="false"/>
 <arcpath id="015" x="65.0" y="876.0" curvePoint="false"/>
 <arcpath id="016" x="65.0" y="932.0" curvePoint="false"/>
 <arcpath id="017" x="65.0" y="986.0" curvePoint="false"/>
 <arcpath id="018" x="65.0" y="1042.0" curvePoint="false"/>
 <arcpath id="019" x="65.0" y="1096.0" curvePoint="false"/>
 <arcpath id="020" x="65.0" y="1152.0" curvePoint="false"/>
 <arcpath id="021" x="65.0" y="1206.0" curvePoint="false"/>
 <arcpath id="022" x="65.0" y="1262.0" curvePoint="false"/>
 <arcpath id="023" x="65.0" y="1316.0" curvePoint="false"/>
 <arcpath id="024" x="65.0" y="1372.0" curvePoint="false"/>
 <arcpath id="025" x="65.0" y="1426.0" curvePoint="false"/>
 <arcpath id="026" x="65.0" y="1482.0" curvePoint="false"/>
 <arcpath id="027" x="65.0" y="1536.0" curvePoint="false"/>
 <arcpath id="028" x="65.0" y="1592.0" curvePoint="false"/>
 <arcpath id="029" x="65.0" y="1646.0" curvePoint="false"/>
 <arcpath id="030" x="65.0" y="1702.0" curvePoint="false"/>
 <arcpath id="031" x="65.0" y="1756.0" curvePoint="false"/>
 <arcpath id="032" x="65.0" y="1812.0" curvePoint="false"/>
 <arcpath id="033" x="65.0" y="1866.0" curvePoint="false"/>
 <arcpath id="034" x="65.0" y="1922.0" curvePoint="false"/>
 <arcpath id="035" x="65.0" y="1976.0" curvePoint="false"/>
 <arcpath id="036" x="65.0" y="2032.0" curvePoint="false"/>
 <arcpath id="037" x="65.0" y="2086.0" curvePoint="false"/>
 <arcpath id="038" x="65.0" y="2142.0" curvePoint="false"/>
 <arcpath id="039" x="65.0" y="2196.0" curvePoint="false"/>
 <arcpath id="040" x="65.0" y="2252.0" curvePoint="false"/>
 <arcpath id="041" x="65.0" y="2306.0" curvePoint="false"/>
 <arcpath id="042" x="65.0" y="2362.0" curvePoint="false"/>
 <arcpath id="043" x="65.0" y="2416.0" curvePoint="false"/>
 <arcpath id="044" x="65.0" y="2472.0" curvePoint="false"/>
 <arcpath id="045" x="65.0" y="2526.0" curvePoint="false"/>
 <arcpath id="046" x="65.0" y="2582.0" curvePoint="false"/>
 <arcpath id="047" x="65.0" y="2636.0" curvePoint="false"/>
 <arcpath id="048" x="65.0" y="2692.0" curvePoint="false"/>
 <arcpath id="049" x="65.0" y="2746.0" curvePoint="false"/>
 <arcpath id="050" x="65.0" y="2802.0" curvePoint="false"/>
 <arcpath id="051" x="65.0" y="2856.0" curvePoint="false"/>
 <arcpath id="052" x="65.0" y="2912.0" curvePoint="false"/>
 <arcpath id="053" x="65.0" y="2966.0" curvePoint="false"/>
 <arcpath id="054" x="65.0" y="3022.0" curvePoint="false"/>
 <arcpath id="055" x="65.0" y="3076.0" curvePoint="false"/>
 <arcpath id="056" x="65.0" y="3132.0" curvePoint="false"/>
 <arcpath id="057" x="65.0" y="3186.0" curvePoint="false"/>
 <arcpath id="058" x="65.0" y="3242.0" curvePoint="false"/>
 <arcpath id="059" x="65.0" y="3296.0" curvePoint="false"/>
 <arcpath id="060" x="65.0" y="3352.0" curvePoint="false"/>
 <arcpath id="061" x="65.0" y="3406.0" curvePoint="false"/>
 <arcpath id="062" x="65.0" y="3462.0" curvePoint="false"/>
 <arcpath id="063" x="65.0" y="3516.0" curvePoint="false"/>
 <arcpath id="064" x="65.0" y="3572.0" curvePoint="false"/>
 <arcpath id="065" x="65.0" y="3626.0" curvePoint="false"/>
 <arcpath id="066" x="65.0" y="3682.0" curvePoint="false"/>
 <arcpath id="067" x="65.0" y="3736.0" curvePoint="false"/>
 <arcpath id="068" x="65.0" y="3792.0" curvePoint="false"/>
 <arcpath id="069" x="65.0" y="3846.0" curvePoint="false"/>
 <arcpath id="070" x="65.0" y="3902.0" curvePoint="false"/>
 <arcpath id="071" x="65.0" y="3956.0" curvePoint="false"/>
 <arcpath id="072" x="65.0" y="4012.0" curvePoint="false"/>
 <arcpath id="073" x="65.0" y="4066.0" curvePoint="false"/>
 <arcpath id="074" x="65.0" y="4122.0" curvePoint="false"/>
 <arcpath id="075" x="65.0" y="4176.0" curvePoint="false"/>
 <arcpath id="076" x="65.0" y="4232.0" curvePoint="false"/>
 <arcpath id="077" x="65.0" y="4286.0" curvePoint="false"/>
 <arcpath id="078" x="65.0" y="4342.0" curvePoint="false"/>
 <arcpath id="079" x="65.0" y="4396.0" curvePoint="false"/>
 <arcpath id="080" x="65.0" y="4452.0" curvePoint="false"/>
 <arcpath id="081" x="65.0" y="4506.0" curvePoint="false"/>
 <arcpath id="082" x="65.0" y="4562.0" curvePoint="false"/>
 <arcpath id="083" x="65.0" y="4616.0" curvePoint="false"/>
 <arcpath id="084" x="65.0" y="4672.0" curvePoint="false"/>
 <arcpath id="085" x="65.0" y="4726.0" curvePoint="false"/>
 <arcpath id="086" x="65.0" y="4782.0" curvePoint="false"/>
 <arcpath id="087" x="65.0" y="4836.0" curvePoint="false"/>
 <arcpath id="088" x="65.0" y="4892.0" curvePoint="false"/>
 <arcpath id="089" x="65.0" y="4946.0" curvePoint="false"/>
 <arcpath id="090" x="65.0" y="5002.0" curvePoint="false"/>
 <arcpath id="091" x="65.0" y="5056.0" curvePoint="false"/>
 <arcpath id="092" x="65.0" y="5112.0" curvePoint="false"/>
 <arcpath id="093" x="65.0" y="5166.0" curvePoint="false"/>
 <arcpath id="094" x="65.0" y="5222.0" curvePoint="false"/>
 <arcpath id="095" x="65.0" y="5276.0" curvePoint="false"/>
 <arcpath id="096" x="65.0" y="5332.0" curvePoint="false"/>
 <arcpath id="097" x="65.0" y="5386.0" curvePoint="false"/>
 <arcpath id="098" x="65.0" y="5442.0" curvePoint="false"/>
 <arcpath id="099" x="65.0" y="5496.0" curvePoint="false"/>
 <arcpath id="100" x="1580.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="1583.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.finish to Keeper.plan.done" source="Keeper.GKTask.finish" target="Keeper.plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1583.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="1583.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="1583.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="1583.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
