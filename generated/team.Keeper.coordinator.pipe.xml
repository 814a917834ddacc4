<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Keeper.coordinator" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="task.Keeper.GKTask">
 <graphics><position x="1543.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKTask</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.begin">
 <graphics><position x="1717.0" y="60.0"/></graphics>
 <name><value>Keeper.GKTask.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.plan.done">
 <graphics><position x="863.0" y="5670.0"/></graphics>
 <name><value>Keeper.plan.done</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.end">
 <graphics><position x="1578.0" y="5450.0"/></graphics>
 <name><value>Keeper.GKTask.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.after.loop">
 <graphics><position x="1508.0" y="4460.0"/></graphics>
 <name><value>Keeper.GKTask.after.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.loop">
 <graphics><position x="1473.0" y="4130.0"/></graphics>
 <name><value>Keeper.GKTask.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="1613.0" y="280.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="738.0" y="2920.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKDefend">
 <graphics><position x="3389.0" y="500.0"/></graphics>
 <name><value>task.Keeper.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.begin">
 <graphics><position x="2864.0" y="500.0"/></graphics>
 <name><value>Keeper.GKDefend.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.end">
 <graphics><position x="3014.0" y="3910.0"/></graphics>
 <name><value>Keeper.GKDefend.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.GKSeeBall.held">
 <graphics><position x="2944.0" y="830.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="2429.0" y="720.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.BallInterception">
 <graphics><position x="5517.0" y="1050.0"/></graphics>
 <name><value>task.Keeper.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.begin">
 <graphics><position x="4332.0" y="1050.0"/></graphics>
 <name><value>Keeper.BallInterception.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.end">
 <graphics><position x="5017.0" y="3690.0"/></graphics>
 <name><value>Keeper.BallInterception.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.loop">
 <graphics><position x="4687.0" y="3470.0"/></graphics>
 <name><value>Keeper.BallInterception.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="4262.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="438.0" y="2590.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="4562.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.LeaveGoal">
 <graphics><position x="6407.0" y="1820.0"/></graphics>
 <name><value>task.Keeper.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.begin">
 <graphics><position x="7492.0" y="1820.0"/></graphics>
 <name><value>Keeper.LeaveGoal.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.end">
 <graphics><position x="7277.0" y="3250.0"/></graphics>
 <name><value>Keeper.LeaveGoal.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.loop">
 <graphics><position x="7417.0" y="3030.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="6597.0" y="2150.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="6898.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="6562.0" y="2370.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="6827.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="6717.0" y="2590.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="7382.0" y="2150.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="7486.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="7816.0" y="2700.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickBall.running">
 <graphics><position x="7318.0" y="2700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="7179.0" y="2370.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="7597.0" y="2700.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CatchBall.running">
 <graphics><position x="7022.0" y="2700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="7632.0" y="2920.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="5951.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="4705.0" y="2370.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running">
 <graphics><position x="4970.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="605.0" y="2590.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="4192.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition">
 <graphics><position x="4612.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="4332.0" y="1820.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running">
 <graphics><position x="4583.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="3707.0" y="2040.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="4297.0" y="2370.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="5044.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="118.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.GoTowardsTheBall">
 <graphics><position x="5354.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.after.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="4918.0" y="1600.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.GoTowardsTheBall.running">
 <graphics><position x="5176.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.GoTowardsTheBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.CatchBall.running">
 <graphics><position x="4985.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.CatchBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInOffGoal.held">
 <graphics><position x="4667.0" y="1380.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="273.0" y="1270.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition_2">
 <graphics><position x="5320.0" y="2150.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running_2">
 <graphics><position x="5560.0" y="1600.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="5262.0" y="2370.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="412.0" y="1270.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="2349.0" y="830.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="2589.0" y="720.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.Go2HomePosition.running">
 <graphics><position x="2289.0" y="1050.0"/></graphics>
 <name><value>Keeper.GKDefend.Go2HomePosition.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.GKHasBall.held">
 <graphics><position x="1920.0" y="280.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall.held</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.DistributeBall2Teammates">
 <graphics><position x="8980.0" y="500.0"/></graphics>
 <name><value>task.Keeper.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.begin">
 <graphics><position x="8673.0" y="500.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.end">
 <graphics><position x="8383.0" y="3030.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.KickBall.running">
 <graphics><position x="8723.0" y="830.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.KickBall.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="153.0" y="4350.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="306.0" y="4350.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKStop">
 <graphics><position x="9415.0" y="4680.0"/></graphics>
 <name><value>task.Keeper.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.begin">
 <graphics><position x="10135.0" y="4680.0"/></graphics>
 <name><value>Keeper.GKStop.begin</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.end">
 <graphics><position x="10205.0" y="5230.0"/></graphics>
 <name><value>Keeper.GKStop.end</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="9455.0" y="4900.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.StopGK.running">
 <graphics><position x="10170.0" y="4900.0"/></graphics>
 <name><value>Keeper.GKStop.StopGK.running</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="9360.0" y="5120.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Keeper.GKTask.when.NOT_GKHasBall">
 <graphics><position x="1378.0" y="170.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKDefend">
 <graphics><position x="1613.0" y="390.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKDefend</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.GKSeeBall">
 <graphics><position x="2904.0" y="610.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.call.BallInterception">
 <graphics><position x="2944.0" y="940.0"/></graphics>
 <name><value>Keeper.GKDefend.call.BallInterception</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInPenaltyArea">
 <graphics><position x="4723.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T0">
 <graphics><position x="4445.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.call.LeaveGoal">
 <graphics><position x="4555.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.call.LeaveGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="7132.0" y="1930.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="6597.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="6597.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.GKClose2Ball">
 <graphics><position x="7446.0" y="1930.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T1">
 <graphics><position x="7452.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.KickBall">
 <graphics><position x="7597.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.KickBall">
 <graphics><position x="7206.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T2">
 <graphics><position x="6935.0" y="2260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CatchBall">
 <graphics><position x="6928.0" y="2480.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall">
 <graphics><position x="7464.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall_2">
 <graphics><position x="6917.0" y="2810.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.exit">
 <graphics><position x="7277.0" y="3140.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.again">
 <graphics><position x="7562.0" y="3140.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.finish">
 <graphics><position x="7312.0" y="3360.0"/></graphics>
 <name><value>Keeper.LeaveGoal.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T1">
 <graphics><position x="5506.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine">
 <graphics><position x="5242.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="4227.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.Back">
 <graphics><position x="4117.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition">
 <graphics><position x="4192.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition">
 <graphics><position x="4082.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="4472.0" y="2260.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="4590.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInCloseGoal">
 <graphics><position x="4367.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.GoTowardsTheBall">
 <graphics><position x="5136.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.start.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="4869.0" y="1710.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.CatchBall">
 <graphics><position x="5032.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.start.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall">
 <graphics><position x="4870.0" y="2810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall_2">
 <graphics><position x="4542.0" y="2810.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInOffGoal">
 <graphics><position x="5093.0" y="1160.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition_2">
 <graphics><position x="4759.0" y="1490.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="4652.0" y="1930.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="5052.0" y="2260.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="5392.0" y="2480.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.exit">
 <graphics><position x="5017.0" y="3580.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.again">
 <graphics><position x="4402.0" y="3580.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.finish">
 <graphics><position x="5017.0" y="3800.0"/></graphics>
 <name><value>Keeper.BallInterception.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="2349.0" y="610.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.start.Go2HomePosition">
 <graphics><position x="2349.0" y="940.0"/></graphics>
 <name><value>Keeper.GKDefend.start.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.stop.Go2HomePosition">
 <graphics><position x="2289.0" y="1930.0"/></graphics>
 <name><value>Keeper.GKDefend.stop.Go2HomePosition</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.finish">
 <graphics><position x="3069.0" y="4020.0"/></graphics>
 <name><value>Keeper.GKDefend.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.when.GKHasBall">
 <graphics><position x="1650.0" y="170.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.DistributeBall2Teammates">
 <graphics><position x="1850.0" y="390.0"/></graphics>
 <name><value>Keeper.GKTask.call.DistributeBall2Teammates</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.start.KickBall">
 <graphics><position x="8673.0" y="610.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.start.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="8163.0" y="2810.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.finish">
 <graphics><position x="8803.0" y="3140.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.exit">
 <graphics><position x="1473.0" y="4240.0"/></graphics>
 <name><value>Keeper.GKTask.loop.exit</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.again">
 <graphics><position x="1698.0" y="4240.0"/></graphics>
 <name><value>Keeper.GKTask.loop.again</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKStop">
 <graphics><position x="1508.0" y="4570.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKStop</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.start.StopGK">
 <graphics><position x="10135.0" y="4790.0"/></graphics>
 <name><value>Keeper.GKStop.start.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.stop.StopGK">
 <graphics><position x="10135.0" y="5010.0"/></graphics>
 <name><value>Keeper.GKStop.stop.StopGK</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.finish">
 <graphics><position x="10170.0" y="5340.0"/></graphics>
 <name><value>Keeper.GKStop.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.finish">
 <graphics><position x="863.0" y="5560.0"/></graphics>
 <name><value>Keeper.GKTask.finish</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.NOT_GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1732.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1726.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1393.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1393.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKTask.when.NOT_GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="753.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="750.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="550.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="550.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="505.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="505.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="797.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="797.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="345.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="345.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="345.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="345.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="345.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="345.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="345.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="345.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="345.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="345.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="805.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="805.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="900.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="900.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="900.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="900.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="1045.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="1045.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="1045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="1045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="1045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="1045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="1045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="1045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="770.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="770.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="770.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="770.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="770.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="770.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="700.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="700.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="655.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="655.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="655.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="655.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="655.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="655.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="1390.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="1393.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to Keeper.GKTask.when.NOT_GKHasBall.held" source="Keeper.GKTask.when.NOT_GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1393.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1396.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1628.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1628.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.GKTask.when.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1393.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1390.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="655.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="655.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="655.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="655.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="655.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="655.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="700.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="700.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="770.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="770.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="770.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="770.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="770.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="770.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1045.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1045.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="1045.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="1045.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1045.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1045.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="1045.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="1045.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="945.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="945.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="900.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="900.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="900.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="900.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="805.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="805.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="805.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="805.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="345.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="345.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="345.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="345.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="345.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="345.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="345.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="345.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="345.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="345.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="797.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="797.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="505.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="505.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="550.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="550.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="750.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="753.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall.held to Keeper.GKTask.call.GKDefend" source="Keeper.GKTask.when.NOT_GKHasBall.held" target="Keeper.GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1628.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1628.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1628.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1628.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to task.Keeper.GKDefend" source="Keeper.GKTask.call.GKDefend" target="task.Keeper.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1628.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1631.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="3404.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="3404.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKDefend to Keeper.GKDefend.begin" source="Keeper.GKTask.call.GKDefend" target="Keeper.GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1628.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1625.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="2879.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="2879.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2879.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2882.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2919.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKSeeBall to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2444.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2444.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2916.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2919.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKDefend.when.GKSeeBall.held" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2922.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2941.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2941.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2959.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2959.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKSeeBall" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2919.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2916.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2444.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2444.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.GKSeeBall.held to Keeper.GKDefend.call.BallInterception" source="Keeper.GKDefend.when.GKSeeBall.held" target="Keeper.GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2959.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2959.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2959.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2959.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to task.Keeper.BallInterception" source="Keeper.GKDefend.call.BallInterception" target="task.Keeper.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2959.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2962.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="5532.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="5532.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.call.BallInterception to Keeper.BallInterception.begin" source="Keeper.GKDefend.call.BallInterception" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2959.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2956.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="4347.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="4347.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInPenaltyArea" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4344.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="4738.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="4738.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="453.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="453.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3909.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3909.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3909.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3909.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3909.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3909.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3909.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3909.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="3909.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="3909.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="3839.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="3839.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3839.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3839.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="3799.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="3799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="018" x="3799.0" y="1646.0" curvePoint="false"/>
 <arcpath id="019" x="3799.0" y="1592.0" curvePoint="false"/>
 <arcpath id="020" x="3799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="021" x="3799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="022" x="3799.0" y="1426.0" curvePoint="false"/>
 <arcpath id="023" x="3799.0" y="1372.0" curvePoint="false"/>
 <arcpath id="024" x="3799.0" y="1316.0" curvePoint="false"/>
 <arcpath id="025" x="3799.0" y="1262.0" curvePoint="false"/>
 <arcpath id="026" x="4735.0" y="1206.0" curvePoint="false"/>
 <arcpath id="027" x="4738.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea.held" source="Keeper.BallInterception.when.BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4738.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4741.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4259.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4259.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="4277.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="4277.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="Keeper.BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4738.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4735.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="3799.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="3799.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="3799.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="3799.0" y="1426.0" curvePoint="false"/>
 <arcpath id="006" x="3799.0" y="1482.0" curvePoint="false"/>
 <arcpath id="007" x="3799.0" y="1536.0" curvePoint="false"/>
 <arcpath id="008" x="3799.0" y="1592.0" curvePoint="false"/>
 <arcpath id="009" x="3799.0" y="1646.0" curvePoint="false"/>
 <arcpath id="010" x="3799.0" y="1702.0" curvePoint="false"/>
 <arcpath id="011" x="3799.0" y="1756.0" curvePoint="false"/>
 <arcpath id="012" x="3839.0" y="1812.0" curvePoint="false"/>
 <arcpath id="013" x="3839.0" y="1866.0" curvePoint="false"/>
 <arcpath id="014" x="3839.0" y="1922.0" curvePoint="false"/>
 <arcpath id="015" x="3839.0" y="1976.0" curvePoint="false"/>
 <arcpath id="016" x="3909.0" y="2032.0" curvePoint="false"/>
 <arcpath id="017" x="3909.0" y="2086.0" curvePoint="false"/>
 <arcpath id="018" x="3909.0" y="2142.0" curvePoint="false"/>
 <arcpath id="019" x="3909.0" y="2196.0" curvePoint="false"/>
 <arcpath id="020" x="3909.0" y="2252.0" curvePoint="false"/>
 <arcpath id="021" x="3909.0" y="2306.0" curvePoint="false"/>
 <arcpath id="022" x="3909.0" y="2362.0" curvePoint="false"/>
 <arcpath id="023" x="3909.0" y="2416.0" curvePoint="false"/>
 <arcpath id="024" x="3909.0" y="2472.0" curvePoint="false"/>
 <arcpath id="025" x="3909.0" y="2526.0" curvePoint="false"/>
 <arcpath id="026" x="453.0" y="2582.0" curvePoint="false"/>
 <arcpath id="027" x="453.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T0" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4277.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4277.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4460.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4460.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0 to Keeper.BallInterception.LeaveOrStay.T0.taken" source="Keeper.BallInterception.LeaveOrStay.T0" target="Keeper.BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4460.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4460.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4577.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4577.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0.taken to Keeper.BallInterception.call.LeaveGoal" source="Keeper.BallInterception.LeaveOrStay.T0.taken" target="Keeper.BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4577.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4577.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4570.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4570.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to task.Keeper.LeaveGoal" source="Keeper.BallInterception.call.LeaveGoal" target="task.Keeper.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4570.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4567.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="6422.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="6422.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to Keeper.LeaveGoal.begin" source="Keeper.BallInterception.call.LeaveGoal" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4570.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4573.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="7507.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="7507.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7507.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7501.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="7147.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="7147.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6913.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6913.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="7166.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="7166.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6922.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6922.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6943.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6943.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6714.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6714.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="7150.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="7147.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7147.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7144.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6594.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6594.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6612.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6612.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7147.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7150.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6714.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6714.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6943.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6943.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="6922.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="6922.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="7166.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="7166.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="6915.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="6915.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="6913.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="6913.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held to Keeper.LeaveGoal.start.CloseTheShotAngle" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" target="Keeper.LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6612.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="6612.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="6612.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="6612.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to action.Keeper.CloseTheShotAngle" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6612.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6609.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6577.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6577.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to Keeper.LeaveGoal.CloseTheShotAngle.running" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="Keeper.LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6612.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6615.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="6842.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="6842.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="action.Keeper.CloseTheShotAngle" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6577.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6577.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6609.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6612.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CloseTheShotAngle.running to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.LeaveGoal.CloseTheShotAngle.running" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6842.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="6842.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6615.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6612.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6732.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6738.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6609.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6612.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6612.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6615.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7114.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7114.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="6879.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="6879.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="7193.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="7193.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="6954.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="6954.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="7429.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="7432.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6612.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6609.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="6738.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="6732.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7507.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="7507.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="7461.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="7461.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6732.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6732.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="6464.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="6464.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="6464.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="6464.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="6464.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="6464.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="6464.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="6464.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="6464.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="6464.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="7458.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="7461.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball.held" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7461.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7464.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="7379.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="7379.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="7397.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="7397.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7461.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="7458.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="6464.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="6464.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="6464.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="6464.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="6464.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="6464.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="6464.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="6464.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="6464.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="6464.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="6732.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="6732.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T1" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7397.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="7400.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="7467.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="7467.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1 to Keeper.LeaveGoal.KickOrCatch.T1.taken" source="Keeper.LeaveGoal.KickOrCatch.T1" target="Keeper.LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7467.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="7467.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="7501.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="7501.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1.taken to Keeper.LeaveGoal.start.KickBall" source="Keeper.LeaveGoal.KickOrCatch.T1.taken" target="Keeper.LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7501.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="7501.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="7612.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="7612.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to action.Keeper.KickBall" source="Keeper.LeaveGoal.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7615.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7524.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7524.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7828.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7831.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.KickBall to Keeper.LeaveGoal.KickBall.running" source="Keeper.LeaveGoal.start.KickBall" target="Keeper.LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="7609.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7134.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7134.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7333.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7333.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.LeaveGoal.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7831.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7828.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="7227.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="7221.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickBall.running to Keeper.LeaveGoal.stop.KickBall" source="Keeper.LeaveGoal.KickBall.running" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7333.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7333.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="7221.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="7221.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.KickBall" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6913.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6913.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="7305.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="7305.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="7215.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="7221.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.KickBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7221.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7221.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7379.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7379.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7441.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7432.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.KickBall" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7221.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7215.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="7305.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="7305.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6913.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6913.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T2" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7397.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="7394.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="6950.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="6950.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2 to Keeper.LeaveGoal.KickOrCatch.T2.taken" source="Keeper.LeaveGoal.KickOrCatch.T2" target="Keeper.LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6950.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="6950.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="7194.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="7194.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2.taken to Keeper.LeaveGoal.start.CatchBall" source="Keeper.LeaveGoal.KickOrCatch.T2.taken" target="Keeper.LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7194.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="7194.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="6943.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="6943.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to action.Keeper.CatchBall" source="Keeper.LeaveGoal.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6943.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6946.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7199.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7199.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7615.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7612.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to Keeper.LeaveGoal.CatchBall.running" source="Keeper.LeaveGoal.start.CatchBall" target="Keeper.LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6943.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="6940.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="7124.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="7124.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="7037.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="7037.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7621.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="7482.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="7479.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7037.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7040.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="7476.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="7479.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7647.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7653.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="7482.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="7479.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7479.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7476.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7094.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7094.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7435.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7432.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.GKHasBall" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7479.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="7482.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7653.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7647.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7615.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6938.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6932.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall_2" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7037.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7034.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="6932.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="6932.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6913.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6907.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="6839.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="6839.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="6926.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="6932.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall_2" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6932.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6932.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="6914.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="6914.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="7423.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="7432.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6932.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="6926.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="6839.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="6839.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6907.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6913.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.exit" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7432.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="7429.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="7295.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="7292.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.loop.exit" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7647.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7644.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="7234.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="7234.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="7289.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="7292.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.LeaveGoal.end" source="Keeper.LeaveGoal.loop.exit" target="Keeper.LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7292.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7292.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="7292.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="7292.0" y="3265.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7292.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7289.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="7234.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="7234.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="7644.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="7647.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.again" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7432.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="7435.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="7577.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="7577.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.LeaveGoal.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="753.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="756.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="7571.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="7577.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to Keeper.LeaveGoal.begin" source="Keeper.LeaveGoal.loop.again" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7577.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7583.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="8015.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="8015.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="8015.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="8015.0" y="2912.0" curvePoint="false"/>
 <arcpath id="006" x="8015.0" y="2856.0" curvePoint="false"/>
 <arcpath id="007" x="8015.0" y="2802.0" curvePoint="false"/>
 <arcpath id="008" x="8015.0" y="2746.0" curvePoint="false"/>
 <arcpath id="009" x="8015.0" y="2692.0" curvePoint="false"/>
 <arcpath id="010" x="8015.0" y="2636.0" curvePoint="false"/>
 <arcpath id="011" x="8015.0" y="2582.0" curvePoint="false"/>
 <arcpath id="012" x="8015.0" y="2526.0" curvePoint="false"/>
 <arcpath id="013" x="8015.0" y="2472.0" curvePoint="false"/>
 <arcpath id="014" x="8015.0" y="2416.0" curvePoint="false"/>
 <arcpath id="015" x="8015.0" y="2362.0" curvePoint="false"/>
 <arcpath id="016" x="8015.0" y="2306.0" curvePoint="false"/>
 <arcpath id="017" x="8015.0" y="2252.0" curvePoint="false"/>
 <arcpath id="018" x="8015.0" y="2196.0" curvePoint="false"/>
 <arcpath id="019" x="8015.0" y="2142.0" curvePoint="false"/>
 <arcpath id="020" x="8015.0" y="2086.0" curvePoint="false"/>
 <arcpath id="021" x="8015.0" y="2032.0" curvePoint="false"/>
 <arcpath id="022" x="8015.0" y="1976.0" curvePoint="false"/>
 <arcpath id="023" x="8015.0" y="1922.0" curvePoint="false"/>
 <arcpath id="024" x="7513.0" y="1866.0" curvePoint="false"/>
 <arcpath id="025" x="7507.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.loop.again to NOT_Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7577.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="7571.0" y="3132.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="3076.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="3022.0" curvePoint="false"/>
 <arcpath id="004" x="756.0" y="2966.0" curvePoint="false"/>
 <arcpath id="005" x="753.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.end to Keeper.LeaveGoal.finish" source="Keeper.LeaveGoal.end" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7292.0" y="3265.0" curvePoint="false"/>
 <arcpath id="001" x="7292.0" y="3296.0" curvePoint="false"/>
 <arcpath id="002" x="7324.0" y="3352.0" curvePoint="false"/>
 <arcpath id="003" x="7327.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.LeaveGoal to Keeper.LeaveGoal.finish" source="task.Keeper.LeaveGoal" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6422.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="6422.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="6404.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="6404.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="6504.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="6504.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="6504.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="6504.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="6504.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="6504.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="6504.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="6504.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="6504.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="6504.0" y="2526.0" curvePoint="false"/>
 <arcpath id="014" x="7104.0" y="2582.0" curvePoint="false"/>
 <arcpath id="015" x="7104.0" y="2636.0" curvePoint="false"/>
 <arcpath id="016" x="6759.0" y="2692.0" curvePoint="false"/>
 <arcpath id="017" x="6759.0" y="2746.0" curvePoint="false"/>
 <arcpath id="018" x="6759.0" y="2802.0" curvePoint="false"/>
 <arcpath id="019" x="6759.0" y="2856.0" curvePoint="false"/>
 <arcpath id="020" x="6759.0" y="2912.0" curvePoint="false"/>
 <arcpath id="021" x="6759.0" y="2966.0" curvePoint="false"/>
 <arcpath id="022" x="7274.0" y="3022.0" curvePoint="false"/>
 <arcpath id="023" x="7274.0" y="3076.0" curvePoint="false"/>
 <arcpath id="024" x="7504.0" y="3132.0" curvePoint="false"/>
 <arcpath id="025" x="7504.0" y="3186.0" curvePoint="false"/>
 <arcpath id="026" x="7462.0" y="3242.0" curvePoint="false"/>
 <arcpath id="027" x="7462.0" y="3296.0" curvePoint="false"/>
 <arcpath id="028" x="7330.0" y="3352.0" curvePoint="false"/>
 <arcpath id="029" x="7327.0" y="3375.0" curvePoint="false"/>
</arc>
<arc id="Keeper.LeaveGoal.finish to Keeper.BallInterception.loop" source="Keeper.LeaveGoal.finish" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7327.0" y="3375.0" curvePoint="false"/>
 <arcpath id="001" x="7327.0" y="3406.0" curvePoint="false"/>
 <arcpath id="002" x="4714.0" y="3462.0" curvePoint="false"/>
 <arcpath id="003" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T1" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4277.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4283.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5521.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5521.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1 to Keeper.BallInterception.LeaveOrStay.T1.taken" source="Keeper.BallInterception.LeaveOrStay.T1" target="Keeper.BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5521.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5521.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5966.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5966.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1.taken to Keeper.BallInterception.start.DefendOnGoalLine" source="Keeper.BallInterception.LeaveOrStay.T1.taken" target="Keeper.BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5966.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5966.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5257.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5257.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5257.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5260.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5721.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5721.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="5350.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="5350.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="4649.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="4649.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="4972.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="4972.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="4853.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="4853.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="4720.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="4720.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to Keeper.BallInterception.DefendOnGoalLine.running" source="Keeper.BallInterception.start.DefendOnGoalLine" target="Keeper.BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5257.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="5254.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4985.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4985.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4720.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4714.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4245.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4242.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running to Keeper.BallInterception.stop.DefendOnGoalLine" source="Keeper.BallInterception.DefendOnGoalLine.running" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4985.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4985.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="5019.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="5019.0" y="1976.0" curvePoint="false"/>
 <arcpath id="004" x="4224.0" y="2032.0" curvePoint="false"/>
 <arcpath id="005" x="4224.0" y="2086.0" curvePoint="false"/>
 <arcpath id="006" x="4224.0" y="2142.0" curvePoint="false"/>
 <arcpath id="007" x="4224.0" y="2196.0" curvePoint="false"/>
 <arcpath id="008" x="4224.0" y="2252.0" curvePoint="false"/>
 <arcpath id="009" x="4224.0" y="2306.0" curvePoint="false"/>
 <arcpath id="010" x="4224.0" y="2362.0" curvePoint="false"/>
 <arcpath id="011" x="4224.0" y="2416.0" curvePoint="false"/>
 <arcpath id="012" x="4239.0" y="2472.0" curvePoint="false"/>
 <arcpath id="013" x="4242.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="620.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="617.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4239.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4242.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4242.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4245.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5219.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5219.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5219.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5219.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5219.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5219.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="4944.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="4944.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4829.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4829.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4829.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4829.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4829.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4829.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4829.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4829.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4699.6" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4242.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4239.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="617.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="620.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.Back" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4277.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4271.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4132.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4132.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back to Keeper.BallInterception.LeaveOrStay.Back.taken" source="Keeper.BallInterception.LeaveOrStay.Back" target="Keeper.BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4132.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4132.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4207.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4207.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back.taken to Keeper.BallInterception.start.Go2HomePosition" source="Keeper.BallInterception.LeaveOrStay.Back.taken" target="Keeper.BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4207.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4207.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4207.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4207.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4207.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4204.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4353.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4347.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to Keeper.BallInterception.Go2HomePosition.running" source="Keeper.BallInterception.start.Go2HomePosition" target="Keeper.BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4207.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4210.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="4598.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="4598.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4347.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4094.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4097.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.BallInterception.Go2HomePosition.running" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4598.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4598.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4100.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4097.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3722.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3722.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="4094.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="4097.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.BallInterception.after.Go2HomePosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4097.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4100.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4609.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4609.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="4627.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="4627.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4097.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4094.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3722.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3722.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition to Keeper.BallInterception.start.DefendOnGoalLine_2" source="Keeper.BallInterception.after.Go2HomePosition" target="Keeper.BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4627.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="4627.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4487.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4487.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4487.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4490.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4714.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4720.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to Keeper.BallInterception.DefendOnGoalLine.running_2" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="Keeper.BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4487.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="4484.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4312.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4312.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4720.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4720.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4608.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_2 to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="Keeper.BallInterception.DefendOnGoalLine.running_2" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4312.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4312.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="4602.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="620.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="623.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="4602.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="4605.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4605.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4608.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5259.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5259.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5259.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5259.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5259.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5259.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="5014.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="5014.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4869.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4869.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4869.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4869.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4869.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4869.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4869.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4869.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4704.4" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4605.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="4602.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="623.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="620.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInCloseGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4338.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="4382.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="4382.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="133.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="133.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="4379.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="4382.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal.held" source="Keeper.BallInterception.when.BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4382.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4385.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4719.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4719.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="5059.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="5059.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="Keeper.BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4382.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="4379.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="133.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="133.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal.held to Keeper.BallInterception.start.GoTowardsTheBall" source="Keeper.BallInterception.when.BallInCloseGoal.held" target="Keeper.BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5059.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="5059.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="5151.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="5151.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to action.Keeper.GoTowardsTheBall" source="Keeper.BallInterception.start.GoTowardsTheBall" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5151.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5148.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4933.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4933.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to Keeper.BallInterception.GoTowardsTheBall.running" source="Keeper.BallInterception.start.GoTowardsTheBall" target="Keeper.BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5151.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="5154.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5191.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5191.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.BallInterception.stop.GoTowardsTheBall" source="action.Keeper.GoTowardsTheBall" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4933.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="4933.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4881.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4884.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.GoTowardsTheBall.running to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.BallInterception.GoTowardsTheBall.running" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5191.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5191.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="4887.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="4884.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6732.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6726.0" y="2582.0" curvePoint="false"/>
 <arcpath id="002" x="3754.0" y="2526.0" curvePoint="false"/>
 <arcpath id="003" x="3754.0" y="2472.0" curvePoint="false"/>
 <arcpath id="004" x="3754.0" y="2416.0" curvePoint="false"/>
 <arcpath id="005" x="3754.0" y="2362.0" curvePoint="false"/>
 <arcpath id="006" x="3754.0" y="2306.0" curvePoint="false"/>
 <arcpath id="007" x="3754.0" y="2252.0" curvePoint="false"/>
 <arcpath id="008" x="3754.0" y="2196.0" curvePoint="false"/>
 <arcpath id="009" x="3754.0" y="2142.0" curvePoint="false"/>
 <arcpath id="010" x="3885.0" y="2086.0" curvePoint="false"/>
 <arcpath id="011" x="3885.0" y="2032.0" curvePoint="false"/>
 <arcpath id="012" x="3654.0" y="1976.0" curvePoint="false"/>
 <arcpath id="013" x="3654.0" y="1922.0" curvePoint="false"/>
 <arcpath id="014" x="3654.0" y="1866.0" curvePoint="false"/>
 <arcpath id="015" x="3654.0" y="1812.0" curvePoint="false"/>
 <arcpath id="016" x="4881.0" y="1756.0" curvePoint="false"/>
 <arcpath id="017" x="4884.0" y="1725.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.BallInterception.after.GoTowardsTheBall" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4884.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4887.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="5369.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="5369.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4884.0" y="1725.0" curvePoint="false"/>
 <arcpath id="001" x="4881.0" y="1756.0" curvePoint="false"/>
 <arcpath id="002" x="3654.0" y="1812.0" curvePoint="false"/>
 <arcpath id="003" x="3654.0" y="1866.0" curvePoint="false"/>
 <arcpath id="004" x="3654.0" y="1922.0" curvePoint="false"/>
 <arcpath id="005" x="3654.0" y="1976.0" curvePoint="false"/>
 <arcpath id="006" x="3885.0" y="2032.0" curvePoint="false"/>
 <arcpath id="007" x="3885.0" y="2086.0" curvePoint="false"/>
 <arcpath id="008" x="3754.0" y="2142.0" curvePoint="false"/>
 <arcpath id="009" x="3754.0" y="2196.0" curvePoint="false"/>
 <arcpath id="010" x="3754.0" y="2252.0" curvePoint="false"/>
 <arcpath id="011" x="3754.0" y="2306.0" curvePoint="false"/>
 <arcpath id="012" x="3754.0" y="2362.0" curvePoint="false"/>
 <arcpath id="013" x="3754.0" y="2416.0" curvePoint="false"/>
 <arcpath id="014" x="3754.0" y="2472.0" curvePoint="false"/>
 <arcpath id="015" x="3754.0" y="2526.0" curvePoint="false"/>
 <arcpath id="016" x="6726.0" y="2582.0" curvePoint="false"/>
 <arcpath id="017" x="6732.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.GoTowardsTheBall to Keeper.BallInterception.start.CatchBall" source="Keeper.BallInterception.after.GoTowardsTheBall" target="Keeper.BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5369.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="5369.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="5047.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="5047.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to action.Keeper.CatchBall" source="Keeper.BallInterception.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5047.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="5044.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4364.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4364.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="4364.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="4364.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="4364.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="4364.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="4692.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="4692.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="4964.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="4964.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="4329.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="4329.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="7609.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="7612.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.CatchBall to Keeper.BallInterception.CatchBall.running" source="Keeper.BallInterception.start.CatchBall" target="Keeper.BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5047.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="5050.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="4754.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="4754.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="5000.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="5000.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7609.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4888.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5000.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="5003.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4873.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4873.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="4979.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="4979.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="4984.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="4984.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="4504.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="4504.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="4504.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="4504.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="4882.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="4885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7647.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7647.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="4888.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="4885.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4885.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4882.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="4539.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="4539.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="4609.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="4609.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="4504.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="4504.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="4504.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="4504.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="4504.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="4504.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="4690.0" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.GKHasBall" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4885.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4888.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="7647.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="7647.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7612.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7603.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="4557.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="4557.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall_2" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5000.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="4997.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="4863.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="4863.0" y="2306.0" curvePoint="false"/>
 <arcpath id="004" x="4960.0" y="2362.0" curvePoint="false"/>
 <arcpath id="005" x="4960.0" y="2416.0" curvePoint="false"/>
 <arcpath id="006" x="4974.0" y="2472.0" curvePoint="false"/>
 <arcpath id="007" x="4974.0" y="2526.0" curvePoint="false"/>
 <arcpath id="008" x="4434.0" y="2582.0" curvePoint="false"/>
 <arcpath id="009" x="4434.0" y="2636.0" curvePoint="false"/>
 <arcpath id="010" x="4434.0" y="2692.0" curvePoint="false"/>
 <arcpath id="011" x="4434.0" y="2746.0" curvePoint="false"/>
 <arcpath id="012" x="4551.0" y="2802.0" curvePoint="false"/>
 <arcpath id="013" x="4557.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.BallInterception.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="6913.0" y="2605.0" curvePoint="false"/>
 <arcpath id="001" x="6919.0" y="2636.0" curvePoint="false"/>
 <arcpath id="002" x="7803.0" y="2692.0" curvePoint="false"/>
 <arcpath id="003" x="7803.0" y="2746.0" curvePoint="false"/>
 <arcpath id="004" x="4563.0" y="2802.0" curvePoint="false"/>
 <arcpath id="005" x="4557.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4557.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4557.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="4609.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="4609.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="4649.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="4649.0" y="3076.0" curvePoint="false"/>
 <arcpath id="006" x="4574.0" y="3132.0" curvePoint="false"/>
 <arcpath id="007" x="4574.0" y="3186.0" curvePoint="false"/>
 <arcpath id="008" x="4574.0" y="3242.0" curvePoint="false"/>
 <arcpath id="009" x="4574.0" y="3296.0" curvePoint="false"/>
 <arcpath id="010" x="4574.0" y="3352.0" curvePoint="false"/>
 <arcpath id="011" x="4574.0" y="3406.0" curvePoint="false"/>
 <arcpath id="012" x="4694.8" y="3462.0" curvePoint="false"/>
 <arcpath id="013" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4557.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="4563.0" y="2802.0" curvePoint="false"/>
 <arcpath id="002" x="7803.0" y="2746.0" curvePoint="false"/>
 <arcpath id="003" x="7803.0" y="2692.0" curvePoint="false"/>
 <arcpath id="004" x="6919.0" y="2636.0" curvePoint="false"/>
 <arcpath id="005" x="6913.0" y="2605.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInOffGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="4350.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5108.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5108.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="288.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="288.0" y="1262.0" curvePoint="false"/>
 <arcpath id="002" x="5105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="003" x="5108.0" y="1175.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal.held" source="Keeper.BallInterception.when.BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5108.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="5111.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="4609.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="4609.0" y="1316.0" curvePoint="false"/>
 <arcpath id="004" x="4682.0" y="1372.0" curvePoint="false"/>
 <arcpath id="005" x="4682.0" y="1395.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to BallInOffGoal" source="Keeper.BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5108.0" y="1175.0" curvePoint="false"/>
 <arcpath id="001" x="5105.0" y="1206.0" curvePoint="false"/>
 <arcpath id="002" x="288.0" y="1262.0" curvePoint="false"/>
 <arcpath id="003" x="288.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal.held to Keeper.BallInterception.start.Go2HomePosition_2" source="Keeper.BallInterception.when.BallInOffGoal.held" target="Keeper.BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4682.0" y="1395.0" curvePoint="false"/>
 <arcpath id="001" x="4682.0" y="1426.0" curvePoint="false"/>
 <arcpath id="002" x="4774.0" y="1482.0" curvePoint="false"/>
 <arcpath id="003" x="4774.0" y="1505.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition_2" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4774.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4771.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="4149.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="4149.0" y="1646.0" curvePoint="false"/>
 <arcpath id="004" x="4149.0" y="1702.0" curvePoint="false"/>
 <arcpath id="005" x="4149.0" y="1756.0" curvePoint="false"/>
 <arcpath id="006" x="4347.0" y="1812.0" curvePoint="false"/>
 <arcpath id="007" x="4347.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to Keeper.BallInterception.Go2HomePosition.running_2" source="Keeper.BallInterception.start.Go2HomePosition_2" target="Keeper.BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4774.0" y="1505.0" curvePoint="false"/>
 <arcpath id="001" x="4777.0" y="1536.0" curvePoint="false"/>
 <arcpath id="002" x="5575.0" y="1592.0" curvePoint="false"/>
 <arcpath id="003" x="5575.0" y="1615.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4353.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="4664.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="4667.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running_2 to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.BallInterception.Go2HomePosition.running_2" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5575.0" y="1615.0" curvePoint="false"/>
 <arcpath id="001" x="5575.0" y="1646.0" curvePoint="false"/>
 <arcpath id="002" x="5229.0" y="1702.0" curvePoint="false"/>
 <arcpath id="003" x="5229.0" y="1756.0" curvePoint="false"/>
 <arcpath id="004" x="4957.0" y="1812.0" curvePoint="false"/>
 <arcpath id="005" x="4957.0" y="1866.0" curvePoint="false"/>
 <arcpath id="006" x="4670.0" y="1922.0" curvePoint="false"/>
 <arcpath id="007" x="4667.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3722.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3728.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="4664.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="4667.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.BallInterception.after.Go2HomePosition_2" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4667.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4670.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="5049.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="5049.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="5335.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="5335.0" y="2165.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4667.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="4664.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3728.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3722.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition_2 to Keeper.BallInterception.start.DefendOnGoalLine_3" source="Keeper.BallInterception.after.Go2HomePosition_2" target="Keeper.BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5335.0" y="2165.0" curvePoint="false"/>
 <arcpath id="001" x="5335.0" y="2196.0" curvePoint="false"/>
 <arcpath id="002" x="5067.0" y="2252.0" curvePoint="false"/>
 <arcpath id="003" x="5067.0" y="2275.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5067.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="5064.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="4726.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="4720.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to Keeper.BallInterception.DefendOnGoalLine.running_3" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="Keeper.BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5067.0" y="2275.0" curvePoint="false"/>
 <arcpath id="001" x="5070.0" y="2306.0" curvePoint="false"/>
 <arcpath id="002" x="5277.0" y="2362.0" curvePoint="false"/>
 <arcpath id="003" x="5277.0" y="2385.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4720.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="4726.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5407.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5407.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_3 to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="Keeper.BallInterception.DefendOnGoalLine.running_3" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5277.0" y="2385.0" curvePoint="false"/>
 <arcpath id="001" x="5277.0" y="2416.0" curvePoint="false"/>
 <arcpath id="002" x="5413.0" y="2472.0" curvePoint="false"/>
 <arcpath id="003" x="5407.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="427.0" y="1285.0" curvePoint="false"/>
 <arcpath id="001" x="427.0" y="1316.0" curvePoint="false"/>
 <arcpath id="002" x="1415.0" y="1372.0" curvePoint="false"/>
 <arcpath id="003" x="1415.0" y="1426.0" curvePoint="false"/>
 <arcpath id="004" x="1415.0" y="1482.0" curvePoint="false"/>
 <arcpath id="005" x="1415.0" y="1536.0" curvePoint="false"/>
 <arcpath id="006" x="1415.0" y="1592.0" curvePoint="false"/>
 <arcpath id="007" x="1415.0" y="1646.0" curvePoint="false"/>
 <arcpath id="008" x="1415.0" y="1702.0" curvePoint="false"/>
 <arcpath id="009" x="1415.0" y="1756.0" curvePoint="false"/>
 <arcpath id="010" x="1415.0" y="1812.0" curvePoint="false"/>
 <arcpath id="011" x="1415.0" y="1866.0" curvePoint="false"/>
 <arcpath id="012" x="1415.0" y="1922.0" curvePoint="false"/>
 <arcpath id="013" x="1415.0" y="1976.0" curvePoint="false"/>
 <arcpath id="014" x="1415.0" y="2032.0" curvePoint="false"/>
 <arcpath id="015" x="1415.0" y="2086.0" curvePoint="false"/>
 <arcpath id="016" x="1415.0" y="2142.0" curvePoint="false"/>
 <arcpath id="017" x="1415.0" y="2196.0" curvePoint="false"/>
 <arcpath id="018" x="1415.0" y="2252.0" curvePoint="false"/>
 <arcpath id="019" x="1415.0" y="2306.0" curvePoint="false"/>
 <arcpath id="020" x="1415.0" y="2362.0" curvePoint="false"/>
 <arcpath id="021" x="1415.0" y="2416.0" curvePoint="false"/>
 <arcpath id="022" x="5401.0" y="2472.0" curvePoint="false"/>
 <arcpath id="023" x="5407.0" y="2495.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5407.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5407.0" y="2526.0" curvePoint="false"/>
 <arcpath id="002" x="5389.0" y="2582.0" curvePoint="false"/>
 <arcpath id="003" x="5389.0" y="2636.0" curvePoint="false"/>
 <arcpath id="004" x="5389.0" y="2692.0" curvePoint="false"/>
 <arcpath id="005" x="5389.0" y="2746.0" curvePoint="false"/>
 <arcpath id="006" x="5389.0" y="2802.0" curvePoint="false"/>
 <arcpath id="007" x="5389.0" y="2856.0" curvePoint="false"/>
 <arcpath id="008" x="5084.0" y="2912.0" curvePoint="false"/>
 <arcpath id="009" x="5084.0" y="2966.0" curvePoint="false"/>
 <arcpath id="010" x="4909.0" y="3022.0" curvePoint="false"/>
 <arcpath id="011" x="4909.0" y="3076.0" curvePoint="false"/>
 <arcpath id="012" x="4909.0" y="3132.0" curvePoint="false"/>
 <arcpath id="013" x="4909.0" y="3186.0" curvePoint="false"/>
 <arcpath id="014" x="4909.0" y="3242.0" curvePoint="false"/>
 <arcpath id="015" x="4909.0" y="3296.0" curvePoint="false"/>
 <arcpath id="016" x="4909.0" y="3352.0" curvePoint="false"/>
 <arcpath id="017" x="4909.0" y="3406.0" curvePoint="false"/>
 <arcpath id="018" x="4709.2" y="3462.0" curvePoint="false"/>
 <arcpath id="019" x="4702.0" y="3485.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5407.0" y="2495.0" curvePoint="false"/>
 <arcpath id="001" x="5401.0" y="2472.0" curvePoint="false"/>
 <arcpath id="002" x="1415.0" y="2416.0" curvePoint="false"/>
 <arcpath id="003" x="1415.0" y="2362.0" curvePoint="false"/>
 <arcpath id="004" x="1415.0" y="2306.0" curvePoint="false"/>
 <arcpath id="005" x="1415.0" y="2252.0" curvePoint="false"/>
 <arcpath id="006" x="1415.0" y="2196.0" curvePoint="false"/>
 <arcpath id="007" x="1415.0" y="2142.0" curvePoint="false"/>
 <arcpath id="008" x="1415.0" y="2086.0" curvePoint="false"/>
 <arcpath id="009" x="1415.0" y="2032.0" curvePoint="false"/>
 <arcpath id="010" x="1415.0" y="1976.0" curvePoint="false"/>
 <arcpath id="011" x="1415.0" y="1922.0" curvePoint="false"/>
 <arcpath id="012" x="1415.0" y="1866.0" curvePoint="false"/>
 <arcpath id="013" x="1415.0" y="1812.0" curvePoint="false"/>
 <arcpath id="014" x="1415.0" y="1756.0" curvePoint="false"/>
 <arcpath id="015" x="1415.0" y="1702.0" curvePoint="false"/>
 <arcpath id="016" x="1415.0" y="1646.0" curvePoint="false"/>
 <arcpath id="017" x="1415.0" y="1592.0" curvePoint="false"/>
 <arcpath id="018" x="1415.0" y="1536.0" curvePoint="false"/>
 <arcpath id="019" x="1415.0" y="1482.0" curvePoint="false"/>
 <arcpath id="020" x="1415.0" y="1426.0" curvePoint="false"/>
 <arcpath id="021" x="1415.0" y="1372.0" curvePoint="false"/>
 <arcpath id="022" x="427.0" y="1316.0" curvePoint="false"/>
 <arcpath id="023" x="427.0" y="1285.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.exit" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4702.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="4705.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="5029.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="5032.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.loop.exit" source="Keeper.GKHasBall" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7647.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7650.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="7724.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="7724.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="7796.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="7796.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="7724.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="7724.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="7724.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="7724.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="7724.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="7724.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="5035.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="5032.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.BallInterception.end" source="Keeper.BallInterception.loop.exit" target="Keeper.BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5032.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="5032.0" y="3626.0" curvePoint="false"/>
 <arcpath id="002" x="5032.0" y="3682.0" curvePoint="false"/>
 <arcpath id="003" x="5032.0" y="3705.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.GKHasBall" source="Keeper.BallInterception.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5032.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="5035.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="7724.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="7724.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="7724.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="7724.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="7724.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="7724.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="7796.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="7796.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="7724.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="7724.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="7650.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="7647.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.again" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4702.0" y="3485.0" curvePoint="false"/>
 <arcpath id="001" x="4699.0" y="3516.0" curvePoint="false"/>
 <arcpath id="002" x="4417.0" y="3572.0" curvePoint="false"/>
 <arcpath id="003" x="4417.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallInterception.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="753.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="750.0" y="2966.0" curvePoint="false"/>
 <arcpath id="002" x="585.0" y="3022.0" curvePoint="false"/>
 <arcpath id="003" x="585.0" y="3076.0" curvePoint="false"/>
 <arcpath id="004" x="585.0" y="3132.0" curvePoint="false"/>
 <arcpath id="005" x="585.0" y="3186.0" curvePoint="false"/>
 <arcpath id="006" x="585.0" y="3242.0" curvePoint="false"/>
 <arcpath id="007" x="585.0" y="3296.0" curvePoint="false"/>
 <arcpath id="008" x="585.0" y="3352.0" curvePoint="false"/>
 <arcpath id="009" x="585.0" y="3406.0" curvePoint="false"/>
 <arcpath id="010" x="585.0" y="3462.0" curvePoint="false"/>
 <arcpath id="011" x="585.0" y="3516.0" curvePoint="false"/>
 <arcpath id="012" x="4411.0" y="3572.0" curvePoint="false"/>
 <arcpath id="013" x="4417.0" y="3595.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to Keeper.BallInterception.begin" source="Keeper.BallInterception.loop.again" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4417.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4423.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="9119.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="9119.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="9119.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="9119.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="9119.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="9119.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="9119.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="9119.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="9119.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="9119.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="9119.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="9119.0" y="2912.0" curvePoint="false"/>
 <arcpath id="014" x="9119.0" y="2856.0" curvePoint="false"/>
 <arcpath id="015" x="9119.0" y="2802.0" curvePoint="false"/>
 <arcpath id="016" x="9119.0" y="2746.0" curvePoint="false"/>
 <arcpath id="017" x="9119.0" y="2692.0" curvePoint="false"/>
 <arcpath id="018" x="9119.0" y="2636.0" curvePoint="false"/>
 <arcpath id="019" x="9119.0" y="2582.0" curvePoint="false"/>
 <arcpath id="020" x="9119.0" y="2526.0" curvePoint="false"/>
 <arcpath id="021" x="9119.0" y="2472.0" curvePoint="false"/>
 <arcpath id="022" x="9119.0" y="2416.0" curvePoint="false"/>
 <arcpath id="023" x="9119.0" y="2362.0" curvePoint="false"/>
 <arcpath id="024" x="9119.0" y="2306.0" curvePoint="false"/>
 <arcpath id="025" x="9119.0" y="2252.0" curvePoint="false"/>
 <arcpath id="026" x="9119.0" y="2196.0" curvePoint="false"/>
 <arcpath id="027" x="9119.0" y="2142.0" curvePoint="false"/>
 <arcpath id="028" x="9119.0" y="2086.0" curvePoint="false"/>
 <arcpath id="029" x="9119.0" y="2032.0" curvePoint="false"/>
 <arcpath id="030" x="9119.0" y="1976.0" curvePoint="false"/>
 <arcpath id="031" x="9119.0" y="1922.0" curvePoint="false"/>
 <arcpath id="032" x="9119.0" y="1866.0" curvePoint="false"/>
 <arcpath id="033" x="9119.0" y="1812.0" curvePoint="false"/>
 <arcpath id="034" x="9119.0" y="1756.0" curvePoint="false"/>
 <arcpath id="035" x="9119.0" y="1702.0" curvePoint="false"/>
 <arcpath id="036" x="9119.0" y="1646.0" curvePoint="false"/>
 <arcpath id="037" x="9119.0" y="1592.0" curvePoint="false"/>
 <arcpath id="038" x="9119.0" y="1536.0" curvePoint="false"/>
 <arcpath id="039" x="9119.0" y="1482.0" curvePoint="false"/>
 <arcpath id="040" x="9119.0" y="1426.0" curvePoint="false"/>
 <arcpath id="041" x="9119.0" y="1372.0" curvePoint="false"/>
 <arcpath id="042" x="9119.0" y="1316.0" curvePoint="false"/>
 <arcpath id="043" x="9119.0" y="1262.0" curvePoint="false"/>
 <arcpath id="044" x="9119.0" y="1206.0" curvePoint="false"/>
 <arcpath id="045" x="9119.0" y="1152.0" curvePoint="false"/>
 <arcpath id="046" x="4356.0" y="1096.0" curvePoint="false"/>
 <arcpath id="047" x="4347.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.loop.again to NOT_Keeper.GKHasBall" source="Keeper.BallInterception.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4417.0" y="3595.0" curvePoint="false"/>
 <arcpath id="001" x="4411.0" y="3572.0" curvePoint="false"/>
 <arcpath id="002" x="585.0" y="3516.0" curvePoint="false"/>
 <arcpath id="003" x="585.0" y="3462.0" curvePoint="false"/>
 <arcpath id="004" x="585.0" y="3406.0" curvePoint="false"/>
 <arcpath id="005" x="585.0" y="3352.0" curvePoint="false"/>
 <arcpath id="006" x="585.0" y="3296.0" curvePoint="false"/>
 <arcpath id="007" x="585.0" y="3242.0" curvePoint="false"/>
 <arcpath id="008" x="585.0" y="3186.0" curvePoint="false"/>
 <arcpath id="009" x="585.0" y="3132.0" curvePoint="false"/>
 <arcpath id="010" x="585.0" y="3076.0" curvePoint="false"/>
 <arcpath id="011" x="585.0" y="3022.0" curvePoint="false"/>
 <arcpath id="012" x="750.0" y="2966.0" curvePoint="false"/>
 <arcpath id="013" x="753.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.end to Keeper.BallInterception.finish" source="Keeper.BallInterception.end" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5032.0" y="3705.0" curvePoint="false"/>
 <arcpath id="001" x="5032.0" y="3736.0" curvePoint="false"/>
 <arcpath id="002" x="5035.0" y="3792.0" curvePoint="false"/>
 <arcpath id="003" x="5032.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.BallInterception to Keeper.BallInterception.finish" source="task.Keeper.BallInterception" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5532.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="5532.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="5514.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="5514.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="5514.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="5514.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="5514.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="5514.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="5817.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="5817.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="6304.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="6304.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="5609.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="5609.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="5731.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="5731.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="5514.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="5514.0" y="1976.0" curvePoint="false"/>
 <arcpath id="018" x="5514.0" y="2032.0" curvePoint="false"/>
 <arcpath id="019" x="5514.0" y="2086.0" curvePoint="false"/>
 <arcpath id="020" x="5694.0" y="2142.0" curvePoint="false"/>
 <arcpath id="021" x="5694.0" y="2196.0" curvePoint="false"/>
 <arcpath id="022" x="5514.0" y="2252.0" curvePoint="false"/>
 <arcpath id="023" x="5514.0" y="2306.0" curvePoint="false"/>
 <arcpath id="024" x="5657.0" y="2362.0" curvePoint="false"/>
 <arcpath id="025" x="5657.0" y="2416.0" curvePoint="false"/>
 <arcpath id="026" x="5766.0" y="2472.0" curvePoint="false"/>
 <arcpath id="027" x="5766.0" y="2526.0" curvePoint="false"/>
 <arcpath id="028" x="5514.0" y="2582.0" curvePoint="false"/>
 <arcpath id="029" x="5514.0" y="2636.0" curvePoint="false"/>
 <arcpath id="030" x="5514.0" y="2692.0" curvePoint="false"/>
 <arcpath id="031" x="5514.0" y="2746.0" curvePoint="false"/>
 <arcpath id="032" x="5514.0" y="2802.0" curvePoint="false"/>
 <arcpath id="033" x="5514.0" y="2856.0" curvePoint="false"/>
 <arcpath id="034" x="5129.0" y="2912.0" curvePoint="false"/>
 <arcpath id="035" x="5129.0" y="2966.0" curvePoint="false"/>
 <arcpath id="036" x="5014.0" y="3022.0" curvePoint="false"/>
 <arcpath id="037" x="5014.0" y="3076.0" curvePoint="false"/>
 <arcpath id="038" x="5014.0" y="3132.0" curvePoint="false"/>
 <arcpath id="039" x="5014.0" y="3186.0" curvePoint="false"/>
 <arcpath id="040" x="5014.0" y="3242.0" curvePoint="false"/>
 <arcpath id="041" x="5014.0" y="3296.0" curvePoint="false"/>
 <arcpath id="042" x="5014.0" y="3352.0" curvePoint="false"/>
 <arcpath id="043" x="5014.0" y="3406.0" curvePoint="false"/>
 <arcpath id="044" x="5014.0" y="3462.0" curvePoint="false"/>
 <arcpath id="045" x="5014.0" y="3516.0" curvePoint="false"/>
 <arcpath id="046" x="4829.0" y="3572.0" curvePoint="false"/>
 <arcpath id="047" x="4829.0" y="3626.0" curvePoint="false"/>
 <arcpath id="048" x="4829.0" y="3682.0" curvePoint="false"/>
 <arcpath id="049" x="4829.0" y="3736.0" curvePoint="false"/>
 <arcpath id="050" x="5029.0" y="3792.0" curvePoint="false"/>
 <arcpath id="051" x="5032.0" y="3815.0" curvePoint="false"/>
</arc>
<arc id="Keeper.BallInterception.finish to Keeper.GKDefend.end" source="Keeper.BallInterception.finish" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="5032.0" y="3815.0" curvePoint="false"/>
 <arcpath id="001" x="5032.0" y="3846.0" curvePoint="false"/>
 <arcpath id="002" x="3032.0" y="3902.0" curvePoint="false"/>
 <arcpath id="003" x="3029.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.NOT_GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2879.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="2876.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="2364.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="2364.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall" source="NOT_Keeper.GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2604.0" y="735.0" curvePoint="false"/>
 <arcpath id="001" x="2604.0" y="712.0" curvePoint="false"/>
 <arcpath id="002" x="2367.0" y="656.0" curvePoint="false"/>
 <arcpath id="003" x="2364.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall.held" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2364.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2361.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2346.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2346.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="2364.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="2364.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to NOT_Keeper.GKSeeBall" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2364.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="2367.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="2604.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="2604.0" y="735.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall.held to Keeper.GKDefend.start.Go2HomePosition" source="Keeper.GKDefend.when.NOT_GKSeeBall.held" target="Keeper.GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2364.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="2364.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="2364.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="2364.0" y="955.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.GKDefend.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2364.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2367.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2861.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2861.0" y="1096.0" curvePoint="false"/>
 <arcpath id="004" x="2826.0" y="1152.0" curvePoint="false"/>
 <arcpath id="005" x="2826.0" y="1206.0" curvePoint="false"/>
 <arcpath id="006" x="2501.0" y="1262.0" curvePoint="false"/>
 <arcpath id="007" x="2501.0" y="1316.0" curvePoint="false"/>
 <arcpath id="008" x="2501.0" y="1372.0" curvePoint="false"/>
 <arcpath id="009" x="2501.0" y="1426.0" curvePoint="false"/>
 <arcpath id="010" x="2501.0" y="1482.0" curvePoint="false"/>
 <arcpath id="011" x="2501.0" y="1536.0" curvePoint="false"/>
 <arcpath id="012" x="2501.0" y="1592.0" curvePoint="false"/>
 <arcpath id="013" x="2501.0" y="1646.0" curvePoint="false"/>
 <arcpath id="014" x="2501.0" y="1702.0" curvePoint="false"/>
 <arcpath id="015" x="2501.0" y="1756.0" curvePoint="false"/>
 <arcpath id="016" x="4341.0" y="1812.0" curvePoint="false"/>
 <arcpath id="017" x="4347.0" y="1835.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to Keeper.GKDefend.Go2HomePosition.running" source="Keeper.GKDefend.start.Go2HomePosition" target="Keeper.GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2364.0" y="955.0" curvePoint="false"/>
 <arcpath id="001" x="2361.0" y="986.0" curvePoint="false"/>
 <arcpath id="002" x="2304.0" y="1042.0" curvePoint="false"/>
 <arcpath id="003" x="2304.0" y="1065.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.GKDefend.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4347.0" y="1835.0" curvePoint="false"/>
 <arcpath id="001" x="4341.0" y="1866.0" curvePoint="false"/>
 <arcpath id="002" x="2307.0" y="1922.0" curvePoint="false"/>
 <arcpath id="003" x="2304.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.Go2HomePosition.running to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKDefend.Go2HomePosition.running" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2304.0" y="1065.0" curvePoint="false"/>
 <arcpath id="001" x="2304.0" y="1096.0" curvePoint="false"/>
 <arcpath id="002" x="2286.0" y="1152.0" curvePoint="false"/>
 <arcpath id="003" x="2286.0" y="1206.0" curvePoint="false"/>
 <arcpath id="004" x="2286.0" y="1262.0" curvePoint="false"/>
 <arcpath id="005" x="2286.0" y="1316.0" curvePoint="false"/>
 <arcpath id="006" x="2286.0" y="1372.0" curvePoint="false"/>
 <arcpath id="007" x="2286.0" y="1426.0" curvePoint="false"/>
 <arcpath id="008" x="2286.0" y="1482.0" curvePoint="false"/>
 <arcpath id="009" x="2286.0" y="1536.0" curvePoint="false"/>
 <arcpath id="010" x="2286.0" y="1592.0" curvePoint="false"/>
 <arcpath id="011" x="2286.0" y="1646.0" curvePoint="false"/>
 <arcpath id="012" x="2286.0" y="1702.0" curvePoint="false"/>
 <arcpath id="013" x="2286.0" y="1756.0" curvePoint="false"/>
 <arcpath id="014" x="2286.0" y="1812.0" curvePoint="false"/>
 <arcpath id="015" x="2286.0" y="1866.0" curvePoint="false"/>
 <arcpath id="016" x="2301.0" y="1922.0" curvePoint="false"/>
 <arcpath id="017" x="2304.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKInPosition to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3722.0" y="2055.0" curvePoint="false"/>
 <arcpath id="001" x="3716.0" y="2032.0" curvePoint="false"/>
 <arcpath id="002" x="2307.0" y="1976.0" curvePoint="false"/>
 <arcpath id="003" x="2304.0" y="1945.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKDefend.end" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2304.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2301.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="2391.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="2391.0" y="2086.0" curvePoint="false"/>
 <arcpath id="004" x="2391.0" y="2142.0" curvePoint="false"/>
 <arcpath id="005" x="2391.0" y="2196.0" curvePoint="false"/>
 <arcpath id="006" x="2391.0" y="2252.0" curvePoint="false"/>
 <arcpath id="007" x="2391.0" y="2306.0" curvePoint="false"/>
 <arcpath id="008" x="2391.0" y="2362.0" curvePoint="false"/>
 <arcpath id="009" x="2391.0" y="2416.0" curvePoint="false"/>
 <arcpath id="010" x="2391.0" y="2472.0" curvePoint="false"/>
 <arcpath id="011" x="2391.0" y="2526.0" curvePoint="false"/>
 <arcpath id="012" x="2591.0" y="2582.0" curvePoint="false"/>
 <arcpath id="013" x="2591.0" y="2636.0" curvePoint="false"/>
 <arcpath id="014" x="2591.0" y="2692.0" curvePoint="false"/>
 <arcpath id="015" x="2591.0" y="2746.0" curvePoint="false"/>
 <arcpath id="016" x="2591.0" y="2802.0" curvePoint="false"/>
 <arcpath id="017" x="2591.0" y="2856.0" curvePoint="false"/>
 <arcpath id="018" x="2591.0" y="2912.0" curvePoint="false"/>
 <arcpath id="019" x="2591.0" y="2966.0" curvePoint="false"/>
 <arcpath id="020" x="2731.0" y="3022.0" curvePoint="false"/>
 <arcpath id="021" x="2731.0" y="3076.0" curvePoint="false"/>
 <arcpath id="022" x="2731.0" y="3132.0" curvePoint="false"/>
 <arcpath id="023" x="2731.0" y="3186.0" curvePoint="false"/>
 <arcpath id="024" x="2731.0" y="3242.0" curvePoint="false"/>
 <arcpath id="025" x="2731.0" y="3296.0" curvePoint="false"/>
 <arcpath id="026" x="2731.0" y="3352.0" curvePoint="false"/>
 <arcpath id="027" x="2731.0" y="3406.0" curvePoint="false"/>
 <arcpath id="028" x="2731.0" y="3462.0" curvePoint="false"/>
 <arcpath id="029" x="2731.0" y="3516.0" curvePoint="false"/>
 <arcpath id="030" x="2826.0" y="3572.0" curvePoint="false"/>
 <arcpath id="031" x="2826.0" y="3626.0" curvePoint="false"/>
 <arcpath id="032" x="2826.0" y="3682.0" curvePoint="false"/>
 <arcpath id="033" x="2826.0" y="3736.0" curvePoint="false"/>
 <arcpath id="034" x="2826.0" y="3792.0" curvePoint="false"/>
 <arcpath id="035" x="2826.0" y="3846.0" curvePoint="false"/>
 <arcpath id="036" x="3026.0" y="3902.0" curvePoint="false"/>
 <arcpath id="037" x="3029.0" y="3925.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2304.0" y="1945.0" curvePoint="false"/>
 <arcpath id="001" x="2307.0" y="1976.0" curvePoint="false"/>
 <arcpath id="002" x="3716.0" y="2032.0" curvePoint="false"/>
 <arcpath id="003" x="3722.0" y="2055.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.end to Keeper.GKDefend.finish" source="Keeper.GKDefend.end" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3029.0" y="3925.0" curvePoint="false"/>
 <arcpath id="001" x="3029.0" y="3956.0" curvePoint="false"/>
 <arcpath id="002" x="3081.0" y="4012.0" curvePoint="false"/>
 <arcpath id="003" x="3084.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKDefend to Keeper.GKDefend.finish" source="task.Keeper.GKDefend" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3404.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="3404.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="3386.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="3386.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="3386.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="3386.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="3386.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="3386.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="3386.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="3386.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="3386.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="3386.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="3386.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="3386.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="3386.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="3386.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="3386.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="3386.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="3386.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="3386.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="3386.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="3386.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="3386.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="3386.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="3386.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="3386.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="3386.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="3386.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="3386.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="3386.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="3386.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="3386.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="3386.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="3386.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="3386.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="3386.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="3386.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="3386.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="3386.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="3386.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="3386.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="3386.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="3386.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="3386.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="3131.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="3131.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="3131.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="3131.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="3131.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="3131.0" y="3186.0" curvePoint="false"/>
 <arcpath id="050" x="3131.0" y="3242.0" curvePoint="false"/>
 <arcpath id="051" x="3131.0" y="3296.0" curvePoint="false"/>
 <arcpath id="052" x="3131.0" y="3352.0" curvePoint="false"/>
 <arcpath id="053" x="3131.0" y="3406.0" curvePoint="false"/>
 <arcpath id="054" x="3131.0" y="3462.0" curvePoint="false"/>
 <arcpath id="055" x="3131.0" y="3516.0" curvePoint="false"/>
 <arcpath id="056" x="3131.0" y="3572.0" curvePoint="false"/>
 <arcpath id="057" x="3131.0" y="3626.0" curvePoint="false"/>
 <arcpath id="058" x="3131.0" y="3682.0" curvePoint="false"/>
 <arcpath id="059" x="3131.0" y="3736.0" curvePoint="false"/>
 <arcpath id="060" x="3131.0" y="3792.0" curvePoint="false"/>
 <arcpath id="061" x="3131.0" y="3846.0" curvePoint="false"/>
 <arcpath id="062" x="3192.0" y="3902.0" curvePoint="false"/>
 <arcpath id="063" x="3192.0" y="3956.0" curvePoint="false"/>
 <arcpath id="064" x="3087.0" y="4012.0" curvePoint="false"/>
 <arcpath id="065" x="3084.0" y="4035.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKDefend.finish to Keeper.GKTask.loop" source="Keeper.GKDefend.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3084.0" y="4035.0" curvePoint="false"/>
 <arcpath id="001" x="3084.0" y="4066.0" curvePoint="false"/>
 <arcpath id="002" x="1485.0" y="4122.0" curvePoint="false"/>
 <arcpath id="003" x="1488.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1732.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1732.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1665.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1665.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Keeper.GKTask.when.GKHasBall" source="Keeper.GKHasBall" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7647.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="7641.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="945.0" y="2802.0" curvePoint="false"/>
 <arcpath id="004" x="995.0" y="2746.0" curvePoint="false"/>
 <arcpath id="005" x="995.0" y="2692.0" curvePoint="false"/>
 <arcpath id="006" x="995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="007" x="995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="008" x="1125.0" y="2526.0" curvePoint="false"/>
 <arcpath id="009" x="1125.0" y="2472.0" curvePoint="false"/>
 <arcpath id="010" x="1125.0" y="2416.0" curvePoint="false"/>
 <arcpath id="011" x="1125.0" y="2362.0" curvePoint="false"/>
 <arcpath id="012" x="1330.0" y="2306.0" curvePoint="false"/>
 <arcpath id="013" x="1330.0" y="2252.0" curvePoint="false"/>
 <arcpath id="014" x="1330.0" y="2196.0" curvePoint="false"/>
 <arcpath id="015" x="1330.0" y="2142.0" curvePoint="false"/>
 <arcpath id="016" x="1330.0" y="2086.0" curvePoint="false"/>
 <arcpath id="017" x="1330.0" y="2032.0" curvePoint="false"/>
 <arcpath id="018" x="1330.0" y="1976.0" curvePoint="false"/>
 <arcpath id="019" x="1330.0" y="1922.0" curvePoint="false"/>
 <arcpath id="020" x="1330.0" y="1866.0" curvePoint="false"/>
 <arcpath id="021" x="1330.0" y="1812.0" curvePoint="false"/>
 <arcpath id="022" x="1330.0" y="1756.0" curvePoint="false"/>
 <arcpath id="023" x="1330.0" y="1702.0" curvePoint="false"/>
 <arcpath id="024" x="1330.0" y="1646.0" curvePoint="false"/>
 <arcpath id="025" x="1330.0" y="1592.0" curvePoint="false"/>
 <arcpath id="026" x="1330.0" y="1536.0" curvePoint="false"/>
 <arcpath id="027" x="1330.0" y="1482.0" curvePoint="false"/>
 <arcpath id="028" x="1330.0" y="1426.0" curvePoint="false"/>
 <arcpath id="029" x="1330.0" y="1372.0" curvePoint="false"/>
 <arcpath id="030" x="1330.0" y="1316.0" curvePoint="false"/>
 <arcpath id="031" x="1330.0" y="1262.0" curvePoint="false"/>
 <arcpath id="032" x="1330.0" y="1206.0" curvePoint="false"/>
 <arcpath id="033" x="1330.0" y="1152.0" curvePoint="false"/>
 <arcpath id="034" x="1330.0" y="1096.0" curvePoint="false"/>
 <arcpath id="035" x="1330.0" y="1042.0" curvePoint="false"/>
 <arcpath id="036" x="1415.0" y="986.0" curvePoint="false"/>
 <arcpath id="037" x="1415.0" y="932.0" curvePoint="false"/>
 <arcpath id="038" x="1415.0" y="876.0" curvePoint="false"/>
 <arcpath id="039" x="1415.0" y="822.0" curvePoint="false"/>
 <arcpath id="040" x="1415.0" y="766.0" curvePoint="false"/>
 <arcpath id="041" x="1415.0" y="712.0" curvePoint="false"/>
 <arcpath id="042" x="1260.0" y="656.0" curvePoint="false"/>
 <arcpath id="043" x="1260.0" y="602.0" curvePoint="false"/>
 <arcpath id="044" x="1260.0" y="546.0" curvePoint="false"/>
 <arcpath id="045" x="1260.0" y="492.0" curvePoint="false"/>
 <arcpath id="046" x="1260.0" y="436.0" curvePoint="false"/>
 <arcpath id="047" x="1260.0" y="382.0" curvePoint="false"/>
 <arcpath id="048" x="1260.0" y="326.0" curvePoint="false"/>
 <arcpath id="049" x="1260.0" y="272.0" curvePoint="false"/>
 <arcpath id="050" x="1662.0" y="216.0" curvePoint="false"/>
 <arcpath id="051" x="1665.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKTask.when.GKHasBall.held" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1665.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1668.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1935.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1935.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKHasBall" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1665.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1662.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1260.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1260.0" y="326.0" curvePoint="false"/>
 <arcpath id="004" x="1260.0" y="382.0" curvePoint="false"/>
 <arcpath id="005" x="1260.0" y="436.0" curvePoint="false"/>
 <arcpath id="006" x="1260.0" y="492.0" curvePoint="false"/>
 <arcpath id="007" x="1260.0" y="546.0" curvePoint="false"/>
 <arcpath id="008" x="1260.0" y="602.0" curvePoint="false"/>
 <arcpath id="009" x="1260.0" y="656.0" curvePoint="false"/>
 <arcpath id="010" x="1415.0" y="712.0" curvePoint="false"/>
 <arcpath id="011" x="1415.0" y="766.0" curvePoint="false"/>
 <arcpath id="012" x="1415.0" y="822.0" curvePoint="false"/>
 <arcpath id="013" x="1415.0" y="876.0" curvePoint="false"/>
 <arcpath id="014" x="1415.0" y="932.0" curvePoint="false"/>
 <arcpath id="015" x="1415.0" y="986.0" curvePoint="false"/>
 <arcpath id="016" x="1330.0" y="1042.0" curvePoint="false"/>
 <arcpath id="017" x="1330.0" y="1096.0" curvePoint="false"/>
 <arcpath id="018" x="1330.0" y="1152.0" curvePoint="false"/>
 <arcpath id="019" x="1330.0" y="1206.0" curvePoint="false"/>
 <arcpath id="020" x="1330.0" y="1262.0" curvePoint="false"/>
 <arcpath id="021" x="1330.0" y="1316.0" curvePoint="false"/>
 <arcpath id="022" x="1330.0" y="1372.0" curvePoint="false"/>
 <arcpath id="023" x="1330.0" y="1426.0" curvePoint="false"/>
 <arcpath id="024" x="1330.0" y="1482.0" curvePoint="false"/>
 <arcpath id="025" x="1330.0" y="1536.0" curvePoint="false"/>
 <arcpath id="026" x="1330.0" y="1592.0" curvePoint="false"/>
 <arcpath id="027" x="1330.0" y="1646.0" curvePoint="false"/>
 <arcpath id="028" x="1330.0" y="1702.0" curvePoint="false"/>
 <arcpath id="029" x="1330.0" y="1756.0" curvePoint="false"/>
 <arcpath id="030" x="1330.0" y="1812.0" curvePoint="false"/>
 <arcpath id="031" x="1330.0" y="1866.0" curvePoint="false"/>
 <arcpath id="032" x="1330.0" y="1922.0" curvePoint="false"/>
 <arcpath id="033" x="1330.0" y="1976.0" curvePoint="false"/>
 <arcpath id="034" x="1330.0" y="2032.0" curvePoint="false"/>
 <arcpath id="035" x="1330.0" y="2086.0" curvePoint="false"/>
 <arcpath id="036" x="1330.0" y="2142.0" curvePoint="false"/>
 <arcpath id="037" x="1330.0" y="2196.0" curvePoint="false"/>
 <arcpath id="038" x="1330.0" y="2252.0" curvePoint="false"/>
 <arcpath id="039" x="1330.0" y="2306.0" curvePoint="false"/>
 <arcpath id="040" x="1125.0" y="2362.0" curvePoint="false"/>
 <arcpath id="041" x="1125.0" y="2416.0" curvePoint="false"/>
 <arcpath id="042" x="1125.0" y="2472.0" curvePoint="false"/>
 <arcpath id="043" x="1125.0" y="2526.0" curvePoint="false"/>
 <arcpath id="044" x="995.0" y="2582.0" curvePoint="false"/>
 <arcpath id="045" x="995.0" y="2636.0" curvePoint="false"/>
 <arcpath id="046" x="995.0" y="2692.0" curvePoint="false"/>
 <arcpath id="047" x="995.0" y="2746.0" curvePoint="false"/>
 <arcpath id="048" x="945.0" y="2802.0" curvePoint="false"/>
 <arcpath id="049" x="945.0" y="2856.0" curvePoint="false"/>
 <arcpath id="050" x="7641.0" y="2912.0" curvePoint="false"/>
 <arcpath id="051" x="7647.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.when.GKHasBall.held to Keeper.GKTask.call.DistributeBall2Teammates" source="Keeper.GKTask.when.GKHasBall.held" target="Keeper.GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1935.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1935.0" y="326.0" curvePoint="false"/>
 <arcpath id="002" x="1865.0" y="382.0" curvePoint="false"/>
 <arcpath id="003" x="1865.0" y="405.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to task.Keeper.DistributeBall2Teammates" source="Keeper.GKTask.call.DistributeBall2Teammates" target="task.Keeper.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1865.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1868.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8995.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8995.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.begin" source="Keeper.GKTask.call.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1865.0" y="405.0" curvePoint="false"/>
 <arcpath id="001" x="1862.0" y="436.0" curvePoint="false"/>
 <arcpath id="002" x="8688.0" y="492.0" curvePoint="false"/>
 <arcpath id="003" x="8688.0" y="515.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.begin to Keeper.DistributeBall2Teammates.start.KickBall" source="Keeper.DistributeBall2Teammates.begin" target="Keeper.DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8688.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8688.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="8688.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="8688.0" y="625.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to action.Keeper.KickBall" source="Keeper.DistributeBall2Teammates.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8688.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="8685.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="8600.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="8600.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="8600.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="8600.0" y="876.0" curvePoint="false"/>
 <arcpath id="006" x="8600.0" y="932.0" curvePoint="false"/>
 <arcpath id="007" x="8600.0" y="986.0" curvePoint="false"/>
 <arcpath id="008" x="8540.0" y="1042.0" curvePoint="false"/>
 <arcpath id="009" x="8540.0" y="1096.0" curvePoint="false"/>
 <arcpath id="010" x="8540.0" y="1152.0" curvePoint="false"/>
 <arcpath id="011" x="8540.0" y="1206.0" curvePoint="false"/>
 <arcpath id="012" x="8540.0" y="1262.0" curvePoint="false"/>
 <arcpath id="013" x="8540.0" y="1316.0" curvePoint="false"/>
 <arcpath id="014" x="8540.0" y="1372.0" curvePoint="false"/>
 <arcpath id="015" x="8540.0" y="1426.0" curvePoint="false"/>
 <arcpath id="016" x="8540.0" y="1482.0" curvePoint="false"/>
 <arcpath id="017" x="8540.0" y="1536.0" curvePoint="false"/>
 <arcpath id="018" x="8540.0" y="1592.0" curvePoint="false"/>
 <arcpath id="019" x="8540.0" y="1646.0" curvePoint="false"/>
 <arcpath id="020" x="8540.0" y="1702.0" curvePoint="false"/>
 <arcpath id="021" x="8540.0" y="1756.0" curvePoint="false"/>
 <arcpath id="022" x="8540.0" y="1812.0" curvePoint="false"/>
 <arcpath id="023" x="8540.0" y="1866.0" curvePoint="false"/>
 <arcpath id="024" x="8420.0" y="1922.0" curvePoint="false"/>
 <arcpath id="025" x="8420.0" y="1976.0" curvePoint="false"/>
 <arcpath id="026" x="8160.0" y="2032.0" curvePoint="false"/>
 <arcpath id="027" x="8160.0" y="2086.0" curvePoint="false"/>
 <arcpath id="028" x="8160.0" y="2142.0" curvePoint="false"/>
 <arcpath id="029" x="8160.0" y="2196.0" curvePoint="false"/>
 <arcpath id="030" x="8160.0" y="2252.0" curvePoint="false"/>
 <arcpath id="031" x="8160.0" y="2306.0" curvePoint="false"/>
 <arcpath id="032" x="8265.0" y="2362.0" curvePoint="false"/>
 <arcpath id="033" x="8265.0" y="2416.0" curvePoint="false"/>
 <arcpath id="034" x="8265.0" y="2472.0" curvePoint="false"/>
 <arcpath id="035" x="8265.0" y="2526.0" curvePoint="false"/>
 <arcpath id="036" x="8105.0" y="2582.0" curvePoint="false"/>
 <arcpath id="037" x="8105.0" y="2636.0" curvePoint="false"/>
 <arcpath id="038" x="7834.0" y="2692.0" curvePoint="false"/>
 <arcpath id="039" x="7831.0" y="2715.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to Keeper.DistributeBall2Teammates.KickBall.running" source="Keeper.DistributeBall2Teammates.start.KickBall" target="Keeper.DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8688.0" y="625.0" curvePoint="false"/>
 <arcpath id="001" x="8691.0" y="656.0" curvePoint="false"/>
 <arcpath id="002" x="8720.0" y="712.0" curvePoint="false"/>
 <arcpath id="003" x="8720.0" y="766.0" curvePoint="false"/>
 <arcpath id="004" x="8738.0" y="822.0" curvePoint="false"/>
 <arcpath id="005" x="8738.0" y="845.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.KickBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="7831.0" y="2715.0" curvePoint="false"/>
 <arcpath id="001" x="7834.0" y="2746.0" curvePoint="false"/>
 <arcpath id="002" x="8175.0" y="2802.0" curvePoint="false"/>
 <arcpath id="003" x="8178.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.KickBall.running to Keeper.DistributeBall2Teammates.stop.KickBall" source="Keeper.DistributeBall2Teammates.KickBall.running" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8738.0" y="845.0" curvePoint="false"/>
 <arcpath id="001" x="8738.0" y="876.0" curvePoint="false"/>
 <arcpath id="002" x="8720.0" y="932.0" curvePoint="false"/>
 <arcpath id="003" x="8720.0" y="986.0" curvePoint="false"/>
 <arcpath id="004" x="8635.0" y="1042.0" curvePoint="false"/>
 <arcpath id="005" x="8635.0" y="1096.0" curvePoint="false"/>
 <arcpath id="006" x="8635.0" y="1152.0" curvePoint="false"/>
 <arcpath id="007" x="8635.0" y="1206.0" curvePoint="false"/>
 <arcpath id="008" x="8635.0" y="1262.0" curvePoint="false"/>
 <arcpath id="009" x="8635.0" y="1316.0" curvePoint="false"/>
 <arcpath id="010" x="8635.0" y="1372.0" curvePoint="false"/>
 <arcpath id="011" x="8635.0" y="1426.0" curvePoint="false"/>
 <arcpath id="012" x="8635.0" y="1482.0" curvePoint="false"/>
 <arcpath id="013" x="8635.0" y="1536.0" curvePoint="false"/>
 <arcpath id="014" x="8635.0" y="1592.0" curvePoint="false"/>
 <arcpath id="015" x="8635.0" y="1646.0" curvePoint="false"/>
 <arcpath id="016" x="8635.0" y="1702.0" curvePoint="false"/>
 <arcpath id="017" x="8635.0" y="1756.0" curvePoint="false"/>
 <arcpath id="018" x="8635.0" y="1812.0" curvePoint="false"/>
 <arcpath id="019" x="8635.0" y="1866.0" curvePoint="false"/>
 <arcpath id="020" x="8635.0" y="1922.0" curvePoint="false"/>
 <arcpath id="021" x="8635.0" y="1976.0" curvePoint="false"/>
 <arcpath id="022" x="8635.0" y="2032.0" curvePoint="false"/>
 <arcpath id="023" x="8635.0" y="2086.0" curvePoint="false"/>
 <arcpath id="024" x="8635.0" y="2142.0" curvePoint="false"/>
 <arcpath id="025" x="8635.0" y="2196.0" curvePoint="false"/>
 <arcpath id="026" x="8635.0" y="2252.0" curvePoint="false"/>
 <arcpath id="027" x="8635.0" y="2306.0" curvePoint="false"/>
 <arcpath id="028" x="8340.0" y="2362.0" curvePoint="false"/>
 <arcpath id="029" x="8340.0" y="2416.0" curvePoint="false"/>
 <arcpath id="030" x="8340.0" y="2472.0" curvePoint="false"/>
 <arcpath id="031" x="8340.0" y="2526.0" curvePoint="false"/>
 <arcpath id="032" x="8210.0" y="2582.0" curvePoint="false"/>
 <arcpath id="033" x="8210.0" y="2636.0" curvePoint="false"/>
 <arcpath id="034" x="8210.0" y="2692.0" curvePoint="false"/>
 <arcpath id="035" x="8210.0" y="2746.0" curvePoint="false"/>
 <arcpath id="036" x="8181.0" y="2802.0" curvePoint="false"/>
 <arcpath id="037" x="8178.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="NOT_Keeper.GKHasBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="753.0" y="2935.0" curvePoint="false"/>
 <arcpath id="001" x="756.0" y="2912.0" curvePoint="false"/>
 <arcpath id="002" x="8175.0" y="2856.0" curvePoint="false"/>
 <arcpath id="003" x="8178.0" y="2825.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to Keeper.DistributeBall2Teammates.end" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="Keeper.DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8178.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8181.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="8380.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="8380.0" y="2966.0" curvePoint="false"/>
 <arcpath id="004" x="8398.0" y="3022.0" curvePoint="false"/>
 <arcpath id="005" x="8398.0" y="3045.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to NOT_Keeper.GKHasBall" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8178.0" y="2825.0" curvePoint="false"/>
 <arcpath id="001" x="8175.0" y="2856.0" curvePoint="false"/>
 <arcpath id="002" x="756.0" y="2912.0" curvePoint="false"/>
 <arcpath id="003" x="753.0" y="2935.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.end to Keeper.DistributeBall2Teammates.finish" source="Keeper.DistributeBall2Teammates.end" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8398.0" y="3045.0" curvePoint="false"/>
 <arcpath id="001" x="8398.0" y="3076.0" curvePoint="false"/>
 <arcpath id="002" x="8815.0" y="3132.0" curvePoint="false"/>
 <arcpath id="003" x="8818.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.finish" source="task.Keeper.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8995.0" y="515.0" curvePoint="false"/>
 <arcpath id="001" x="8995.0" y="546.0" curvePoint="false"/>
 <arcpath id="002" x="9040.0" y="602.0" curvePoint="false"/>
 <arcpath id="003" x="9040.0" y="656.0" curvePoint="false"/>
 <arcpath id="004" x="8800.0" y="712.0" curvePoint="false"/>
 <arcpath id="005" x="8800.0" y="766.0" curvePoint="false"/>
 <arcpath id="006" x="9104.0" y="822.0" curvePoint="false"/>
 <arcpath id="007" x="9104.0" y="876.0" curvePoint="false"/>
 <arcpath id="008" x="8800.0" y="932.0" curvePoint="false"/>
 <arcpath id="009" x="8800.0" y="986.0" curvePoint="false"/>
 <arcpath id="010" x="8800.0" y="1042.0" curvePoint="false"/>
 <arcpath id="011" x="8800.0" y="1096.0" curvePoint="false"/>
 <arcpath id="012" x="8800.0" y="1152.0" curvePoint="false"/>
 <arcpath id="013" x="8800.0" y="1206.0" curvePoint="false"/>
 <arcpath id="014" x="8800.0" y="1262.0" curvePoint="false"/>
 <arcpath id="015" x="8800.0" y="1316.0" curvePoint="false"/>
 <arcpath id="016" x="8800.0" y="1372.0" curvePoint="false"/>
 <arcpath id="017" x="8800.0" y="1426.0" curvePoint="false"/>
 <arcpath id="018" x="8800.0" y="1482.0" curvePoint="false"/>
 <arcpath id="019" x="8800.0" y="1536.0" curvePoint="false"/>
 <arcpath id="020" x="8800.0" y="1592.0" curvePoint="false"/>
 <arcpath id="021" x="8800.0" y="1646.0" curvePoint="false"/>
 <arcpath id="022" x="8800.0" y="1702.0" curvePoint="false"/>
 <arcpath id="023" x="8800.0" y="1756.0" curvePoint="false"/>
 <arcpath id="024" x="8800.0" y="1812.0" curvePoint="false"/>
 <arcpath id="025" x="8800.0" y="1866.0" curvePoint="false"/>
 <arcpath id="026" x="8800.0" y="1922.0" curvePoint="false"/>
 <arcpath id="027" x="8800.0" y="1976.0" curvePoint="false"/>
 <arcpath id="028" x="8800.0" y="2032.0" curvePoint="false"/>
 <arcpath id="029" x="8800.0" y="2086.0" curvePoint="false"/>
 <arcpath id="030" x="8800.0" y="2142.0" curvePoint="false"/>
 <arcpath id="031" x="8800.0" y="2196.0" curvePoint="false"/>
 <arcpath id="032" x="8800.0" y="2252.0" curvePoint="false"/>
 <arcpath id="033" x="8800.0" y="2306.0" curvePoint="false"/>
 <arcpath id="034" x="8800.0" y="2362.0" curvePoint="false"/>
 <arcpath id="035" x="8800.0" y="2416.0" curvePoint="false"/>
 <arcpath id="036" x="8800.0" y="2472.0" curvePoint="false"/>
 <arcpath id="037" x="8800.0" y="2526.0" curvePoint="false"/>
 <arcpath id="038" x="8800.0" y="2582.0" curvePoint="false"/>
 <arcpath id="039" x="8800.0" y="2636.0" curvePoint="false"/>
 <arcpath id="040" x="8800.0" y="2692.0" curvePoint="false"/>
 <arcpath id="041" x="8800.0" y="2746.0" curvePoint="false"/>
 <arcpath id="042" x="8800.0" y="2802.0" curvePoint="false"/>
 <arcpath id="043" x="8800.0" y="2856.0" curvePoint="false"/>
 <arcpath id="044" x="8800.0" y="2912.0" curvePoint="false"/>
 <arcpath id="045" x="8800.0" y="2966.0" curvePoint="false"/>
 <arcpath id="046" x="8800.0" y="3022.0" curvePoint="false"/>
 <arcpath id="047" x="8800.0" y="3076.0" curvePoint="false"/>
 <arcpath id="048" x="8821.0" y="3132.0" curvePoint="false"/>
 <arcpath id="049" x="8818.0" y="3155.0" curvePoint="false"/>
</arc>
<arc id="Keeper.DistributeBall2Teammates.finish to Keeper.GKTask.loop" source="Keeper.DistributeBall2Teammates.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="8818.0" y="3155.0" curvePoint="false"/>
 <arcpath id="001" x="8818.0" y="3186.0" curvePoint="false"/>
 <arcpath id="002" x="8800.0" y="3242.0" curvePoint="false"/>
 <arcpath id="003" x="8800.0" y="3296.0" curvePoint="false"/>
 <arcpath id="004" x="8800.0" y="3352.0" curvePoint="false"/>
 <arcpath id="005" x="8800.0" y="3406.0" curvePoint="false"/>
 <arcpath id="006" x="8800.0" y="3462.0" curvePoint="false"/>
 <arcpath id="007" x="8800.0" y="3516.0" curvePoint="false"/>
 <arcpath id="008" x="8800.0" y="3572.0" curvePoint="false"/>
 <arcpath id="009" x="8800.0" y="3626.0" curvePoint="false"/>
 <arcpath id="010" x="8800.0" y="3682.0" curvePoint="false"/>
 <arcpath id="011" x="8800.0" y="3736.0" curvePoint="false"/>
 <arcpath id="012" x="8800.0" y="3792.0" curvePoint="false"/>
 <arcpath id="013" x="8800.0" y="3846.0" curvePoint="false"/>
 <arcpath id="014" x="8800.0" y="3902.0" curvePoint="false"/>
 <arcpath id="015" x="8800.0" y="3956.0" curvePoint="false"/>
 <arcpath id="016" x="8800.0" y="4012.0" curvePoint="false"/>
 <arcpath id="017" x="8800.0" y="4066.0" curvePoint="false"/>
 <arcpath id="018" x="1491.0" y="4122.0" curvePoint="false"/>
 <arcpath id="019" x="1488.0" y="4145.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.exit" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1488.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="1485.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="1488.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="1488.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GameOver to Keeper.GKTask.loop.exit" source="Keeper.GameOver" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="168.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="168.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="1485.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="1488.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GKTask.after.loop" source="Keeper.GKTask.loop.exit" target="Keeper.GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1488.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1491.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="1505.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="1505.0" y="4396.0" curvePoint="false"/>
 <arcpath id="004" x="1523.0" y="4452.0" curvePoint="false"/>
 <arcpath id="005" x="1523.0" y="4475.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GameOver" source="Keeper.GKTask.loop.exit" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1488.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1485.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="168.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="168.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.again" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1488.0" y="4145.0" curvePoint="false"/>
 <arcpath id="001" x="1491.0" y="4176.0" curvePoint="false"/>
 <arcpath id="002" x="1710.0" y="4232.0" curvePoint="false"/>
 <arcpath id="003" x="1713.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GameOver to Keeper.GKTask.loop.again" source="NOT_Keeper.GameOver" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="321.0" y="4365.0" curvePoint="false"/>
 <arcpath id="001" x="321.0" y="4342.0" curvePoint="false"/>
 <arcpath id="002" x="1713.0" y="4286.0" curvePoint="false"/>
 <arcpath id="003" x="1713.0" y="4255.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to Keeper.GKTask.begin" source="Keeper.GKTask.loop.again" target="Keeper.GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1716.0" y="4232.0" curvePoint="false"/>
 <arcpath id="002" x="9282.0" y="4176.0" curvePoint="false"/>
 <arcpath id="003" x="9282.0" y="4122.0" curvePoint="false"/>
 <arcpath id="004" x="9282.0" y="4066.0" curvePoint="false"/>
 <arcpath id="005" x="9282.0" y="4012.0" curvePoint="false"/>
 <arcpath id="006" x="9282.0" y="3956.0" curvePoint="false"/>
 <arcpath id="007" x="9282.0" y="3902.0" curvePoint="false"/>
 <arcpath id="008" x="9282.0" y="3846.0" curvePoint="false"/>
 <arcpath id="009" x="9282.0" y="3792.0" curvePoint="false"/>
 <arcpath id="010" x="9282.0" y="3736.0" curvePoint="false"/>
 <arcpath id="011" x="9282.0" y="3682.0" curvePoint="false"/>
 <arcpath id="012" x="9282.0" y="3626.0" curvePoint="false"/>
 <arcpath id="013" x="9282.0" y="3572.0" curvePoint="false"/>
 <arcpath id="014" x="9282.0" y="3516.0" curvePoint="false"/>
 <arcpath id="015" x="9282.0" y="3462.0" curvePoint="false"/>
 <arcpath id="016" x="9282.0" y="3406.0" curvePoint="false"/>
 <arcpath id="017" x="9282.0" y="3352.0" curvePoint="false"/>
 <arcpath id="018" x="9282.0" y="3296.0" curvePoint="false"/>
 <arcpath id="019" x="9282.0" y="3242.0" curvePoint="false"/>
 <arcpath id="020" x="9282.0" y="3186.0" curvePoint="false"/>
 <arcpath id="021" x="9282.0" y="3132.0" curvePoint="false"/>
 <arcpath id="022" x="9282.0" y="3076.0" curvePoint="false"/>
 <arcpath id="023" x="9282.0" y="3022.0" curvePoint="false"/>
 <arcpath id="024" x="9282.0" y="2966.0" curvePoint="false"/>
 <arcpath id="025" x="9282.0" y="2912.0" curvePoint="false"/>
 <arcpath id="026" x="9282.0" y="2856.0" curvePoint="false"/>
 <arcpath id="027" x="9282.0" y="2802.0" curvePoint="false"/>
 <arcpath id="028" x="9282.0" y="2746.0" curvePoint="false"/>
 <arcpath id="029" x="9282.0" y="2692.0" curvePoint="false"/>
 <arcpath id="030" x="9282.0" y="2636.0" curvePoint="false"/>
 <arcpath id="031" x="9282.0" y="2582.0" curvePoint="false"/>
 <arcpath id="032" x="9282.0" y="2526.0" curvePoint="false"/>
 <arcpath id="033" x="9282.0" y="2472.0" curvePoint="false"/>
 <arcpath id="034" x="9282.0" y="2416.0" curvePoint="false"/>
 <arcpath id="035" x="9282.0" y="2362.0" curvePoint="false"/>
 <arcpath id="036" x="9282.0" y="2306.0" curvePoint="false"/>
 <arcpath id="037" x="9282.0" y="2252.0" curvePoint="false"/>
 <arcpath id="038" x="9282.0" y="2196.0" curvePoint="false"/>
 <arcpath id="039" x="9282.0" y="2142.0" curvePoint="false"/>
 <arcpath id="040" x="9282.0" y="2086.0" curvePoint="false"/>
 <arcpath id="041" x="9282.0" y="2032.0" curvePoint="false"/>
 <arcpath id="042" x="9282.0" y="1976.0" curvePoint="false"/>
 <arcpath id="043" x="9282.0" y="1922.0" curvePoint="false"/>
 <arcpath id="044" x="9282.0" y="1866.0" curvePoint="false"/>
 <arcpath id="045" x="9282.0" y="1812.0" curvePoint="false"/>
 <arcpath id="046" x="9282.0" y="1756.0" curvePoint="false"/>
 <arcpath id="047" x="9282.0" y="1702.0" curvePoint="false"/>
 <arcpath id="048" x="9282.0" y="1646.0" curvePoint="false"/>
 <arcpath id="049" x="9282.0" y="1592.0" curvePoint="false"/>
 <arcpath id="050" x="9282.0" y="1536.0" curvePoint="false"/>
 <arcpath id="051" x="9282.0" y="1482.0" curvePoint="false"/>
 <arcpath id="052" x="9282.0" y="1426.0" curvePoint="false"/>
 <arcpath id="053" x="9282.0" y="1372.0" curvePoint="false"/>
 <arcpath id="054" x="9282.0" y="1316.0" curvePoint="false"/>
 <arcpath id="055" x="9282.0" y="1262.0" curvePoint="false"/>
 <arcpath id="056" x="9282.0" y="1206.0" curvePoint="false"/>
 <arcpath id="057" x="9282.0" y="1152.0" curvePoint="false"/>
 <arcpath id="058" x="9282.0" y="1096.0" curvePoint="false"/>
 <arcpath id="059" x="9282.0" y="1042.0" curvePoint="false"/>
 <arcpath id="060" x="9282.0" y="986.0" curvePoint="false"/>
 <arcpath id="061" x="9282.0" y="932.0" curvePoint="false"/>
 <arcpath id="062" x="9282.0" y="876.0" curvePoint="false"/>
 <arcpath id="063" x="9282.0" y="822.0" curvePoint="false"/>
 <arcpath id="064" x="9282.0" y="766.0" curvePoint="false"/>
 <arcpath id="065" x="9282.0" y="712.0" curvePoint="false"/>
 <arcpath id="066" x="9282.0" y="656.0" curvePoint="false"/>
 <arcpath id="067" x="9282.0" y="602.0" curvePoint="false"/>
 <arcpath id="068" x="9282.0" y="546.0" curvePoint="false"/>
 <arcpath id="069" x="9282.0" y="492.0" curvePoint="false"/>
 <arcpath id="070" x="9282.0" y="436.0" curvePoint="false"/>
 <arcpath id="071" x="9282.0" y="382.0" curvePoint="false"/>
 <arcpath id="072" x="9282.0" y="326.0" curvePoint="false"/>
 <arcpath id="073" x="9282.0" y="272.0" curvePoint="false"/>
 <arcpath id="074" x="9282.0" y="216.0" curvePoint="false"/>
 <arcpath id="075" x="9282.0" y="162.0" curvePoint="false"/>
 <arcpath id="076" x="1738.0" y="106.0" curvePoint="false"/>
 <arcpath id="077" x="1732.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.loop.again to NOT_Keeper.GameOver" source="Keeper.GKTask.loop.again" target="NOT_Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1713.0" y="4255.0" curvePoint="false"/>
 <arcpath id="001" x="1713.0" y="4286.0" curvePoint="false"/>
 <arcpath id="002" x="321.0" y="4342.0" curvePoint="false"/>
 <arcpath id="003" x="321.0" y="4365.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.after.loop to Keeper.GKTask.call.GKStop" source="Keeper.GKTask.after.loop" target="Keeper.GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1523.0" y="4475.0" curvePoint="false"/>
 <arcpath id="001" x="1523.0" y="4506.0" curvePoint="false"/>
 <arcpath id="002" x="1523.0" y="4562.0" curvePoint="false"/>
 <arcpath id="003" x="1523.0" y="4585.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to task.Keeper.GKStop" source="Keeper.GKTask.call.GKStop" target="task.Keeper.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1523.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="1520.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="9430.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="9430.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.call.GKStop to Keeper.GKStop.begin" source="Keeper.GKTask.call.GKStop" target="Keeper.GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1523.0" y="4585.0" curvePoint="false"/>
 <arcpath id="001" x="1526.0" y="4616.0" curvePoint="false"/>
 <arcpath id="002" x="10150.0" y="4672.0" curvePoint="false"/>
 <arcpath id="003" x="10150.0" y="4695.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.begin to Keeper.GKStop.start.StopGK" source="Keeper.GKStop.begin" target="Keeper.GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10150.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="10150.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="10150.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="10150.0" y="4805.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to action.Keeper.StopGK" source="Keeper.GKStop.start.StopGK" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10150.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="10147.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="9470.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="9470.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.start.StopGK to Keeper.GKStop.StopGK.running" source="Keeper.GKStop.start.StopGK" target="Keeper.GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10150.0" y="4805.0" curvePoint="false"/>
 <arcpath id="001" x="10153.0" y="4836.0" curvePoint="false"/>
 <arcpath id="002" x="10185.0" y="4892.0" curvePoint="false"/>
 <arcpath id="003" x="10185.0" y="4915.0" curvePoint="false"/>
</arc>
<arc id="action.Keeper.StopGK to Keeper.GKStop.stop.StopGK" source="action.Keeper.StopGK" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9470.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="9470.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="10147.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="10150.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.StopGK.running to Keeper.GKStop.stop.StopGK" source="Keeper.GKStop.StopGK.running" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10185.0" y="4915.0" curvePoint="false"/>
 <arcpath id="001" x="10185.0" y="4946.0" curvePoint="false"/>
 <arcpath id="002" x="10153.0" y="5002.0" curvePoint="false"/>
 <arcpath id="003" x="10150.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStopped to Keeper.GKStop.stop.StopGK" source="Keeper.GKStopped" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9375.0" y="5135.0" curvePoint="false"/>
 <arcpath id="001" x="9375.0" y="5112.0" curvePoint="false"/>
 <arcpath id="002" x="10147.0" y="5056.0" curvePoint="false"/>
 <arcpath id="003" x="10150.0" y="5025.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStop.end" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10150.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="10153.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="10202.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="10202.0" y="5166.0" curvePoint="false"/>
 <arcpath id="004" x="10220.0" y="5222.0" curvePoint="false"/>
 <arcpath id="005" x="10220.0" y="5245.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStopped" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10150.0" y="5025.0" curvePoint="false"/>
 <arcpath id="001" x="10147.0" y="5056.0" curvePoint="false"/>
 <arcpath id="002" x="9375.0" y="5112.0" curvePoint="false"/>
 <arcpath id="003" x="9375.0" y="5135.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.end to Keeper.GKStop.finish" source="Keeper.GKStop.end" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10220.0" y="5245.0" curvePoint="false"/>
 <arcpath id="001" x="10220.0" y="5276.0" curvePoint="false"/>
 <arcpath id="002" x="10188.0" y="5332.0" curvePoint="false"/>
 <arcpath id="003" x="10185.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKStop to Keeper.GKStop.finish" source="task.Keeper.GKStop" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="9430.0" y="4695.0" curvePoint="false"/>
 <arcpath id="001" x="9430.0" y="4726.0" curvePoint="false"/>
 <arcpath id="002" x="9412.0" y="4782.0" curvePoint="false"/>
 <arcpath id="003" x="9412.0" y="4836.0" curvePoint="false"/>
 <arcpath id="004" x="9412.0" y="4892.0" curvePoint="false"/>
 <arcpath id="005" x="9412.0" y="4946.0" curvePoint="false"/>
 <arcpath id="006" x="9412.0" y="5002.0" curvePoint="false"/>
 <arcpath id="007" x="9412.0" y="5056.0" curvePoint="false"/>
 <arcpath id="008" x="9517.0" y="5112.0" curvePoint="false"/>
 <arcpath id="009" x="9517.0" y="5166.0" curvePoint="false"/>
 <arcpath id="010" x="9412.0" y="5222.0" curvePoint="false"/>
 <arcpath id="011" x="9412.0" y="5276.0" curvePoint="false"/>
 <arcpath id="012" x="10182.0" y="5332.0" curvePoint="false"/>
 <arcpath id="013" x="10185.0" y="5355.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKStop.finish to Keeper.GKTask.end" source="Keeper.GKStop.finish" target="Keeper.GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="10185.0" y="5355.0" curvePoint="false"/>
 <arcpath id="001" x="10185.0" y="5386.0" curvePoint="false"/>
 <arcpath id="002" x="1593.0" y="5442.0" curvePoint="false"/>
 <arcpath id="003" x="1593.0" y="5465.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.end to Keeper.GKTask.finish" source="Keeper.GKTask.end" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1593.0" y="5465.0" curvePoint="false"/>
 <arcpath id="001" x="1593.0" y="5496.0" curvePoint="false"/>
 <arcpath id="002" x="881.0" y="5552.0" curvePoint="false"/>
 <arcpath id="003" x="878.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="task.Keeper.GKTask to Keeper.GKTask.finish" source="task.Keeper.GKTask" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1558.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="1558.0" y="106.0" curvePoint="false"/>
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
 <arcpath id="100" x="875.0" y="5552.0" curvePoint="false"/>
 <arcpath id="101" x="878.0" y="5575.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKTask.finish to Keeper.plan.done" source="Keeper.GKTask.finish" target="Keeper.plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="878.0" y="5575.0" curvePoint="false"/>
 <arcpath id="001" x="878.0" y="5606.0" curvePoint="false"/>
 <arcpath id="002" x="878.0" y="5662.0" curvePoint="false"/>
 <arcpath id="003" x="878.0" y="5685.0" curvePoint="false"/>
</arc>
</net>
</pnml>
