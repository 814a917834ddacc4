<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="BallInGoal">
 <graphics><position x="60.0" y="60.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="140.0" y="60.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="60.0" y="140.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="140.0" y="140.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="60.0" y="220.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="140.0" y="220.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="60.0" y="300.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="140.0" y="300.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallMoving2Goal">
 <graphics><position x="60.0" y="380.0"/></graphics>
 <name><value>predicate.BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="140.0" y="380.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallStopped">
 <graphics><position x="60.0" y="460.0"/></graphics>
 <name><value>predicate.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallStopped">
 <graphics><position x="140.0" y="460.0"/></graphics>
 <name><value>predicate.NOT_BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInGoal">
 <graphics><position x="60.0" y="540.0"/></graphics>
 <name><value>predicate.Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInGoal">
 <graphics><position x="140.0" y="540.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInCloseGoal">
 <graphics><position x="60.0" y="620.0"/></graphics>
 <name><value>predicate.Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInCloseGoal">
 <graphics><position x="140.0" y="620.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPenaltyArea">
 <graphics><position x="60.0" y="700.0"/></graphics>
 <name><value>predicate.Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPenaltyArea">
 <graphics><position x="140.0" y="700.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInOffGoal">
 <graphics><position x="60.0" y="780.0"/></graphics>
 <name><value>predicate.Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInOffGoal">
 <graphics><position x="140.0" y="780.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKClose2Ball">
 <graphics><position x="60.0" y="860.0"/></graphics>
 <name><value>predicate.Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKClose2Ball">
 <graphics><position x="140.0" y="860.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="60.0" y="940.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="140.0" y="940.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKInPosition">
 <graphics><position x="60.0" y="1020.0"/></graphics>
 <name><value>predicate.Keeper.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKInPosition">
 <graphics><position x="140.0" y="1020.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStopped">
 <graphics><position x="60.0" y="1100.0"/></graphics>
 <name><value>predicate.Keeper.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKStopped">
 <graphics><position x="140.0" y="1100.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameStart">
 <graphics><position x="60.0" y="1180.0"/></graphics>
 <name><value>predicate.Keeper.GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameStart">
 <graphics><position x="140.0" y="1180.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameStart</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GameOver">
 <graphics><position x="60.0" y="1260.0"/></graphics>
 <name><value>predicate.Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GameOver">
 <graphics><position x="140.0" y="1260.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GameOver</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKSeeBall">
 <graphics><position x="60.0" y="1340.0"/></graphics>
 <name><value>predicate.Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKSeeBall">
 <graphics><position x="140.0" y="1340.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="60.0" y="1420.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="140.0" y="1420.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="60.0" y="1500.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="140.0" y="1500.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="60.0" y="1580.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="140.0" y="1580.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="60.0" y="1660.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="140.0" y="1660.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="60.0" y="1740.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="140.0" y="1740.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CloseTheShotAngle">
 <graphics><position x="540.0" y="60.0"/></graphics>
 <name><value>action.Keeper.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.KickBall">
 <graphics><position x="540.0" y="140.0"/></graphics>
 <name><value>action.Keeper.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.CatchBall">
 <graphics><position x="540.0" y="220.0"/></graphics>
 <name><value>action.Keeper.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.DefendOnGoalLine">
 <graphics><position x="540.0" y="300.0"/></graphics>
 <name><value>action.Keeper.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.Go2HomePosition">
 <graphics><position x="540.0" y="380.0"/></graphics>
 <name><value>action.Keeper.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.GoTowardsTheBall">
 <graphics><position x="540.0" y="460.0"/></graphics>
 <name><value>action.Keeper.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Keeper.StopGK">
 <graphics><position x="540.0" y="540.0"/></graphics>
 <name><value>action.Keeper.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKTask">
 <graphics><position x="700.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKTask</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.begin">
 <graphics><position x="700.0" y="140.0"/></graphics>
 <name><value>Keeper.GKTask.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.plan.done">
 <graphics><position x="700.0" y="220.0"/></graphics>
 <name><value>Keeper.plan.done</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.end">
 <graphics><position x="700.0" y="300.0"/></graphics>
 <name><value>Keeper.GKTask.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.after.loop">
 <graphics><position x="700.0" y="380.0"/></graphics>
 <name><value>Keeper.GKTask.after.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.loop">
 <graphics><position x="700.0" y="460.0"/></graphics>
 <name><value>Keeper.GKTask.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.NOT_GKHasBall.held">
 <graphics><position x="700.0" y="540.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKDefend">
 <graphics><position x="780.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.begin">
 <graphics><position x="700.0" y="620.0"/></graphics>
 <name><value>Keeper.GKDefend.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.end">
 <graphics><position x="700.0" y="700.0"/></graphics>
 <name><value>Keeper.GKDefend.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.GKSeeBall.held">
 <graphics><position x="700.0" y="780.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.BallInterception">
 <graphics><position x="860.0" y="60.0"/></graphics>
 <name><value>task.Keeper.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.begin">
 <graphics><position x="700.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.end">
 <graphics><position x="700.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.loop">
 <graphics><position x="700.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInPenaltyArea.held">
 <graphics><position x="700.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T0.taken">
 <graphics><position x="700.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.LeaveGoal">
 <graphics><position x="940.0" y="60.0"/></graphics>
 <name><value>task.Keeper.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.begin">
 <graphics><position x="700.0" y="1260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.end">
 <graphics><position x="700.0" y="1340.0"/></graphics>
 <name><value>Keeper.LeaveGoal.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.loop">
 <graphics><position x="700.0" y="1420.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held">
 <graphics><position x="700.0" y="1500.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CloseTheShotAngle.running">
 <graphics><position x="700.0" y="1580.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CloseTheShotAngle.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.when.GKClose2Ball.held">
 <graphics><position x="700.0" y="1660.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T1.taken">
 <graphics><position x="700.0" y="1740.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickBall.running">
 <graphics><position x="700.0" y="1820.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.KickOrCatch.T2.taken">
 <graphics><position x="700.0" y="1900.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.LeaveGoal.CatchBall.running">
 <graphics><position x="700.0" y="1980.0"/></graphics>
 <name><value>Keeper.LeaveGoal.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.T1.taken">
 <graphics><position x="780.0" y="140.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running">
 <graphics><position x="780.0" y="220.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.LeaveOrStay.Back.taken">
 <graphics><position x="780.0" y="300.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition">
 <graphics><position x="780.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running">
 <graphics><position x="780.0" y="460.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_2">
 <graphics><position x="780.0" y="540.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInCloseGoal.held">
 <graphics><position x="780.0" y="620.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.GoTowardsTheBall">
 <graphics><position x="780.0" y="700.0"/></graphics>
 <name><value>Keeper.BallInterception.after.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.GoTowardsTheBall.running">
 <graphics><position x="780.0" y="780.0"/></graphics>
 <name><value>Keeper.BallInterception.GoTowardsTheBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.CatchBall.running">
 <graphics><position x="780.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.CatchBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.when.BallInOffGoal.held">
 <graphics><position x="780.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.after.Go2HomePosition_2">
 <graphics><position x="780.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.after.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.Go2HomePosition.running_2">
 <graphics><position x="780.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.Go2HomePosition.running#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.BallInterception.DefendOnGoalLine.running_3">
 <graphics><position x="780.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.DefendOnGoalLine.running#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.when.NOT_GKSeeBall.held">
 <graphics><position x="780.0" y="1260.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKDefend.Go2HomePosition.running">
 <graphics><position x="780.0" y="1340.0"/></graphics>
 <name><value>Keeper.GKDefend.Go2HomePosition.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKTask.when.GKHasBall.held">
 <graphics><position x="780.0" y="1420.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.DistributeBall2Teammates">
 <graphics><position x="1020.0" y="60.0"/></graphics>
 <name><value>task.Keeper.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.begin">
 <graphics><position x="780.0" y="1500.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.end">
 <graphics><position x="780.0" y="1580.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.DistributeBall2Teammates.KickBall.running">
 <graphics><position x="780.0" y="1660.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.KickBall.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Keeper.GKStop">
 <graphics><position x="1100.0" y="60.0"/></graphics>
 <name><value>task.Keeper.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.begin">
 <graphics><position x="780.0" y="1740.0"/></graphics>
 <name><value>Keeper.GKStop.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.end">
 <graphics><position x="780.0" y="1820.0"/></graphics>
 <name><value>Keeper.GKStop.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKStop.StopGK.running">
 <graphics><position x="780.0" y="1900.0"/></graphics>
 <name><value>Keeper.GKStop.StopGK.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.PassBackToKeeper">
 <graphics><position x="540.0" y="620.0"/></graphics>
 <name><value>action.Back.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.ClearBallUpfield">
 <graphics><position x="540.0" y="700.0"/></graphics>
 <name><value>action.Back.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.LetBallGo">
 <graphics><position x="540.0" y="780.0"/></graphics>
 <name><value>action.Back.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.GetOpen">
 <graphics><position x="540.0" y="860.0"/></graphics>
 <name><value>action.Back.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.MarkAttacker">
 <graphics><position x="540.0" y="940.0"/></graphics>
 <name><value>action.Back.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.TackleAttacker">
 <graphics><position x="540.0" y="1020.0"/></graphics>
 <name><value>action.Back.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.HoldZone">
 <graphics><position x="540.0" y="1100.0"/></graphics>
 <name><value>action.Back.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.DefenderTask">
 <graphics><position x="1180.0" y="60.0"/></graphics>
 <name><value>task.Back.DefenderTask</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.begin">
 <graphics><position x="780.0" y="1980.0"/></graphics>
 <name><value>Back.DefenderTask.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.DefHasBall.held">
 <graphics><position x="860.0" y="140.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.PlayTheBall">
 <graphics><position x="1260.0" y="60.0"/></graphics>
 <name><value>task.Back.PlayTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.begin">
 <graphics><position x="860.0" y="220.0"/></graphics>
 <name><value>Back.PlayTheBall.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.end">
 <graphics><position x="860.0" y="300.0"/></graphics>
 <name><value>Back.PlayTheBall.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.PassBack.taken">
 <graphics><position x="860.0" y="380.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassBackToKeeper.running">
 <graphics><position x="860.0" y="460.0"/></graphics>
 <name><value>Back.PlayTheBall.PassBackToKeeper.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.PassOrClear.Clear.taken">
 <graphics><position x="860.0" y="540.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear.taken</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.after.ClearBallUpfield">
 <graphics><position x="860.0" y="620.0"/></graphics>
 <name><value>Back.PlayTheBall.after.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.PlayTheBall.ClearBallUpfield.running">
 <graphics><position x="860.0" y="700.0"/></graphics>
 <name><value>Back.PlayTheBall.ClearBallUpfield.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.ReleaseBall">
 <graphics><position x="1340.0" y="60.0"/></graphics>
 <name><value>task.Back.ReleaseBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.begin">
 <graphics><position x="860.0" y="780.0"/></graphics>
 <name><value>Back.ReleaseBall.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.end">
 <graphics><position x="860.0" y="860.0"/></graphics>
 <name><value>Back.ReleaseBall.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.ReleaseBall.LetBallGo.running">
 <graphics><position x="860.0" y="940.0"/></graphics>
 <name><value>Back.ReleaseBall.LetBallGo.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held">
 <graphics><position x="860.0" y="1020.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.GetOpen.running">
 <graphics><position x="860.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderTask.GetOpen.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held">
 <graphics><position x="860.0" y="1180.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="task.Back.Engage">
 <graphics><position x="1420.0" y="60.0"/></graphics>
 <name><value>task.Back.Engage</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.begin">
 <graphics><position x="860.0" y="1260.0"/></graphics>
 <name><value>Back.Engage.begin</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.end">
 <graphics><position x="860.0" y="1340.0"/></graphics>
 <name><value>Back.Engage.end</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.after.MarkAttacker">
 <graphics><position x="860.0" y="1420.0"/></graphics>
 <name><value>Back.Engage.after.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.MarkAttacker.running">
 <graphics><position x="860.0" y="1500.0"/></graphics>
 <name><value>Back.Engage.MarkAttacker.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.Engage.TackleAttacker.running">
 <graphics><position x="860.0" y="1580.0"/></graphics>
 <name><value>Back.Engage.TackleAttacker.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held">
 <graphics><position x="860.0" y="1660.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefenderTask.HoldZone.running">
 <graphics><position x="860.0" y="1740.0"/></graphics>
 <name><value>Back.DefenderTask.HoldZone.running</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="BlockedBallLosesSpeed">
 <graphics><position x="300.0" y="60.0"/></graphics>
 <name><value>BlockedBallLosesSpeed</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentAttacks">
 <graphics><position x="380.0" y="60.0"/></graphics>
 <name><value>OpponentAttacks</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.25</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentShoots">
 <graphics><position x="300.0" y="140.0"/></graphics>
 <name><value>OpponentShoots</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallReachesCloseGoal">
 <graphics><position x="380.0" y="140.0"/></graphics>
 <name><value>BallReachesCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallEntersGoal">
 <graphics><position x="300.0" y="220.0"/></graphics>
 <name><value>BallEntersGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallClearedFromCloseGoal">
 <graphics><position x="380.0" y="220.0"/></graphics>
 <name><value>BallClearedFromCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="BallLeavesPenaltyArea">
 <graphics><position x="300.0" y="300.0"/></graphics>
 <name><value>BallLeavesPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="OpponentRecoversBall">
 <graphics><position x="380.0" y="300.0"/></graphics>
 <name><value>OpponentRecoversBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.35</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="CaughtBallStops">
 <graphics><position x="300.0" y="380.0"/></graphics>
 <name><value>CaughtBallStops</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal">
 <graphics><position x="380.0" y="380.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal">
 <graphics><position x="300.0" y="460.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal">
 <graphics><position x="380.0" y="460.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal">
 <graphics><position x="300.0" y="540.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="380.0" y="540.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="300.0" y="620.0"/></graphics>
 <name><value>Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>3.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLeavesPosition">
 <graphics><position x="380.0" y="620.0"/></graphics>
 <name><value>Keeper.GKLeavesPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>10.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.BallMovesAwayFromGK">
 <graphics><position x="300.0" y="700.0"/></graphics>
 <name><value>Keeper.BallMovesAwayFromGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKStartsMoving">
 <graphics><position x="380.0" y="700.0"/></graphics>
 <name><value>Keeper.GKStartsMoving</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GameEnds">
 <graphics><position x="300.0" y="780.0"/></graphics>
 <name><value>Keeper.GameEnds</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.000833</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKLosesSightOfBall">
 <graphics><position x="380.0" y="780.0"/></graphics>
 <name><value>Keeper.GKLosesSightOfBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.0167</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKSeesBallAgain">
 <graphics><position x="300.0" y="860.0"/></graphics>
 <name><value>Keeper.GKSeesBallAgain</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.AttackerShakesOffMarker">
 <graphics><position x="380.0" y="860.0"/></graphics>
 <name><value>Back.AttackerShakesOffMarker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.3</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkingEndsWithTheAttack">
 <graphics><position x="300.0" y="940.0"/></graphics>
 <name><value>Back.MarkingEndsWithTheAttack</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PassCollected">
 <graphics><position x="380.0" y="940.0"/></graphics>
 <name><value>Back.PassCollected</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ThrowReachesDefender">
 <graphics><position x="300.0" y="1020.0"/></graphics>
 <name><value>Back.ThrowReachesDefender</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ChanceToReceiveGone">
 <graphics><position x="380.0" y="1020.0"/></graphics>
 <name><value>Back.ChanceToReceiveGone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderDispossessed">
 <graphics><position x="300.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderDispossessed</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.125</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CloseTheShotAngle.GKClose2Ball">
 <graphics><position x="540.0" y="1240.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CloseTheShotAngle.BallStopped">
 <graphics><position x="540.0" y="1320.0"/></graphics>
 <name><value>Keeper.CloseTheShotAngle.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.9</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.KickBall.NOT_GKHasBall">
 <graphics><position x="540.0" y="1400.0"/></graphics>
 <name><value>Keeper.KickBall.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.CatchBall.GKHasBall">
 <graphics><position x="540.0" y="1480.0"/></graphics>
 <name><value>Keeper.CatchBall.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal">
 <graphics><position x="540.0" y="1560.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea">
 <graphics><position x="540.0" y="1640.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal">
 <graphics><position x="540.0" y="1720.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.DefendOnGoalLine.BallStopped">
 <graphics><position x="540.0" y="1800.0"/></graphics>
 <name><value>Keeper.DefendOnGoalLine.BallStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.6</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.Go2HomePosition.GKInPosition">
 <graphics><position x="540.0" y="1880.0"/></graphics>
 <name><value>Keeper.Go2HomePosition.GKInPosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GoTowardsTheBall.GKClose2Ball">
 <graphics><position x="540.0" y="1960.0"/></graphics>
 <name><value>Keeper.GoTowardsTheBall.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.StopGK.GKStopped">
 <graphics><position x="540.0" y="2040.0"/></graphics>
 <name><value>Keeper.StopGK.GKStopped</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>5.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Keeper.GKTask.when.NOT_GKHasBall">
 <graphics><position x="860.0" y="1820.0"/></graphics>
 <name><value>Keeper.GKTask.when.NOT_GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKDefend">
 <graphics><position x="860.0" y="1900.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKDefend</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.GKSeeBall">
 <graphics><position x="860.0" y="1980.0"/></graphics>
 <name><value>Keeper.GKDefend.when.GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.call.BallInterception">
 <graphics><position x="940.0" y="140.0"/></graphics>
 <name><value>Keeper.GKDefend.call.BallInterception</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInPenaltyArea">
 <graphics><position x="940.0" y="220.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T0">
 <graphics><position x="940.0" y="300.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T0</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.call.LeaveGoal">
 <graphics><position x="940.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.call.LeaveGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.NOT_GKClose2Ball">
 <graphics><position x="940.0" y="460.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.NOT_GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CloseTheShotAngle">
 <graphics><position x="940.0" y="540.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CloseTheShotAngle">
 <graphics><position x="940.0" y="620.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CloseTheShotAngle</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.when.GKClose2Ball">
 <graphics><position x="940.0" y="700.0"/></graphics>
 <name><value>Keeper.LeaveGoal.when.GKClose2Ball</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T1">
 <graphics><position x="940.0" y="780.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.KickBall">
 <graphics><position x="940.0" y="860.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.KickBall">
 <graphics><position x="940.0" y="940.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.KickOrCatch.T2">
 <graphics><position x="940.0" y="1020.0"/></graphics>
 <name><value>Keeper.LeaveGoal.KickOrCatch.T2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.start.CatchBall">
 <graphics><position x="940.0" y="1100.0"/></graphics>
 <name><value>Keeper.LeaveGoal.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall">
 <graphics><position x="940.0" y="1180.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.stop.CatchBall_2">
 <graphics><position x="940.0" y="1260.0"/></graphics>
 <name><value>Keeper.LeaveGoal.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.exit">
 <graphics><position x="940.0" y="1340.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.loop.again">
 <graphics><position x="940.0" y="1420.0"/></graphics>
 <name><value>Keeper.LeaveGoal.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.LeaveGoal.finish">
 <graphics><position x="940.0" y="1500.0"/></graphics>
 <name><value>Keeper.LeaveGoal.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.T1">
 <graphics><position x="940.0" y="1580.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.T1</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.45</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine">
 <graphics><position x="940.0" y="1660.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine">
 <graphics><position x="940.0" y="1740.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.LeaveOrStay.Back">
 <graphics><position x="940.0" y="1820.0"/></graphics>
 <name><value>Keeper.BallInterception.LeaveOrStay.Back</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.1</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition">
 <graphics><position x="940.0" y="1900.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition">
 <graphics><position x="940.0" y="1980.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_2">
 <graphics><position x="1020.0" y="140.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_2">
 <graphics><position x="1020.0" y="220.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInCloseGoal">
 <graphics><position x="1020.0" y="300.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.GoTowardsTheBall">
 <graphics><position x="1020.0" y="380.0"/></graphics>
 <name><value>Keeper.BallInterception.start.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.GoTowardsTheBall">
 <graphics><position x="1020.0" y="460.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.GoTowardsTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.CatchBall">
 <graphics><position x="1020.0" y="540.0"/></graphics>
 <name><value>Keeper.BallInterception.start.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall">
 <graphics><position x="1020.0" y="620.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.CatchBall_2">
 <graphics><position x="1020.0" y="700.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.CatchBall#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.when.BallInOffGoal">
 <graphics><position x="1020.0" y="780.0"/></graphics>
 <name><value>Keeper.BallInterception.when.BallInOffGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.Go2HomePosition_2">
 <graphics><position x="1020.0" y="860.0"/></graphics>
 <name><value>Keeper.BallInterception.start.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.Go2HomePosition_2">
 <graphics><position x="1020.0" y="940.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.Go2HomePosition#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.start.DefendOnGoalLine_3">
 <graphics><position x="1020.0" y="1020.0"/></graphics>
 <name><value>Keeper.BallInterception.start.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.stop.DefendOnGoalLine_3">
 <graphics><position x="1020.0" y="1100.0"/></graphics>
 <name><value>Keeper.BallInterception.stop.DefendOnGoalLine#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.exit">
 <graphics><position x="1020.0" y="1180.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.loop.again">
 <graphics><position x="1020.0" y="1260.0"/></graphics>
 <name><value>Keeper.BallInterception.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.BallInterception.finish">
 <graphics><position x="1020.0" y="1340.0"/></graphics>
 <name><value>Keeper.BallInterception.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.when.NOT_GKSeeBall">
 <graphics><position x="1020.0" y="1420.0"/></graphics>
 <name><value>Keeper.GKDefend.when.NOT_GKSeeBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.start.Go2HomePosition">
 <graphics><position x="1020.0" y="1500.0"/></graphics>
 <name><value>Keeper.GKDefend.start.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.stop.Go2HomePosition">
 <graphics><position x="1020.0" y="1580.0"/></graphics>
 <name><value>Keeper.GKDefend.stop.Go2HomePosition</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKDefend.finish">
 <graphics><position x="1020.0" y="1660.0"/></graphics>
 <name><value>Keeper.GKDefend.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.when.GKHasBall">
 <graphics><position x="1020.0" y="1740.0"/></graphics>
 <name><value>Keeper.GKTask.when.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.DistributeBall2Teammates">
 <graphics><position x="1020.0" y="1820.0"/></graphics>
 <name><value>Keeper.GKTask.call.DistributeBall2Teammates</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.start.KickBall">
 <graphics><position x="1020.0" y="1900.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.start.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.stop.KickBall">
 <graphics><position x="1020.0" y="1980.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.stop.KickBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.DistributeBall2Teammates.finish">
 <graphics><position x="1100.0" y="140.0"/></graphics>
 <name><value>Keeper.DistributeBall2Teammates.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.exit">
 <graphics><position x="1100.0" y="220.0"/></graphics>
 <name><value>Keeper.GKTask.loop.exit</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.loop.again">
 <graphics><position x="1100.0" y="300.0"/></graphics>
 <name><value>Keeper.GKTask.loop.again</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.call.GKStop">
 <graphics><position x="1100.0" y="380.0"/></graphics>
 <name><value>Keeper.GKTask.call.GKStop</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.start.StopGK">
 <graphics><position x="1100.0" y="460.0"/></graphics>
 <name><value>Keeper.GKStop.start.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.stop.StopGK">
 <graphics><position x="1100.0" y="540.0"/></graphics>
 <name><value>Keeper.GKStop.stop.StopGK</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKStop.finish">
 <graphics><position x="1100.0" y="620.0"/></graphics>
 <name><value>Keeper.GKStop.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Keeper.GKTask.finish">
 <graphics><position x="1100.0" y="700.0"/></graphics>
 <name><value>Keeper.GKTask.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>2</value></priority>
</transition>
<transition id="Back.PassBackToKeeper.DefPassing">
 <graphics><position x="540.0" y="2120.0"/></graphics>
 <name><value>Back.PassBackToKeeper.DefPassing</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal">
 <graphics><position x="540.0" y="2200.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal">
 <graphics><position x="540.0" y="2280.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea">
 <graphics><position x="540.0" y="2360.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.LetBallGo.DefNoBall">
 <graphics><position x="540.0" y="2440.0"/></graphics>
 <name><value>Back.LetBallGo.DefNoBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.GetOpen.DefOpen">
 <graphics><position x="540.0" y="2520.0"/></graphics>
 <name><value>Back.GetOpen.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkAttacker.DefMarking">
 <graphics><position x="540.0" y="2600.0"/></graphics>
 <name><value>Back.MarkAttacker.DefMarking</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.7</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.TackleAttacker.DefHasBall">
 <graphics><position x="540.0" y="2680.0"/></graphics>
 <name><value>Back.TackleAttacker.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.HoldZone.DefOpen">
 <graphics><position x="540.0" y="2760.0"/></graphics>
 <name><value>Back.HoldZone.DefOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.DefHasBall">
 <graphics><position x="1100.0" y="780.0"/></graphics>
 <name><value>Back.DefenderTask.when.DefHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.PlayTheBall">
 <graphics><position x="1100.0" y="860.0"/></graphics>
 <name><value>Back.DefenderTask.call.PlayTheBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.PassBack">
 <graphics><position x="1100.0" y="940.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.PassBack</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.PassBackToKeeper">
 <graphics><position x="1100.0" y="1020.0"/></graphics>
 <name><value>Back.PlayTheBall.start.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.PassBackToKeeper">
 <graphics><position x="1100.0" y="1100.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.PassBackToKeeper</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.PassOrClear.Clear">
 <graphics><position x="1100.0" y="1180.0"/></graphics>
 <name><value>Back.PlayTheBall.PassOrClear.Clear</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.5</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.start.ClearBallUpfield">
 <graphics><position x="1100.0" y="1260.0"/></graphics>
 <name><value>Back.PlayTheBall.start.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield">
 <graphics><position x="1100.0" y="1340.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.stop.ClearBallUpfield_2">
 <graphics><position x="1100.0" y="1420.0"/></graphics>
 <name><value>Back.PlayTheBall.stop.ClearBallUpfield#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.call.ReleaseBall">
 <graphics><position x="1100.0" y="1500.0"/></graphics>
 <name><value>Back.PlayTheBall.call.ReleaseBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.start.LetBallGo">
 <graphics><position x="1100.0" y="1580.0"/></graphics>
 <name><value>Back.ReleaseBall.start.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.stop.LetBallGo">
 <graphics><position x="1100.0" y="1660.0"/></graphics>
 <name><value>Back.ReleaseBall.stop.LetBallGo</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ReleaseBall.finish">
 <graphics><position x="1100.0" y="1740.0"/></graphics>
 <name><value>Back.ReleaseBall.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.PlayTheBall.finish">
 <graphics><position x="1100.0" y="1820.0"/></graphics>
 <name><value>Back.PlayTheBall.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall">
 <graphics><position x="1100.0" y="1900.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.GetOpen">
 <graphics><position x="1100.0" y="1980.0"/></graphics>
 <name><value>Back.DefenderTask.start.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.GetOpen">
 <graphics><position x="1180.0" y="140.0"/></graphics>
 <name><value>Back.DefenderTask.stop.GetOpen</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea">
 <graphics><position x="1180.0" y="220.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.call.Engage">
 <graphics><position x="1180.0" y="300.0"/></graphics>
 <name><value>Back.DefenderTask.call.Engage</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.MarkAttacker">
 <graphics><position x="1180.0" y="380.0"/></graphics>
 <name><value>Back.Engage.start.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker">
 <graphics><position x="1180.0" y="460.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.MarkAttacker_2">
 <graphics><position x="1180.0" y="540.0"/></graphics>
 <name><value>Back.Engage.stop.MarkAttacker#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.start.TackleAttacker">
 <graphics><position x="1180.0" y="620.0"/></graphics>
 <name><value>Back.Engage.start.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker">
 <graphics><position x="1180.0" y="700.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.stop.TackleAttacker_2">
 <graphics><position x="1180.0" y="780.0"/></graphics>
 <name><value>Back.Engage.stop.TackleAttacker#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.Engage.finish">
 <graphics><position x="1180.0" y="860.0"/></graphics>
 <name><value>Back.Engage.finish</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea">
 <graphics><position x="1180.0" y="940.0"/></graphics>
 <name><value>Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.start.HoldZone">
 <graphics><position x="1180.0" y="1020.0"/></graphics>
 <name><value>Back.DefenderTask.start.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone">
 <graphics><position x="1180.0" y="1100.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_2">
 <graphics><position x="1180.0" y="1180.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#2</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.DefenderTask.stop.HoldZone_3">
 <graphics><position x="1180.0" y="1260.0"/></graphics>
 <name><value>Back.DefenderTask.stop.HoldZone#3</value><graphics><offset x="0.0" y="0.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>false</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="BallStopped to BlockedBallLosesSpeed" source="BallStopped" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BlockedBallLosesSpeed" source="BallMoving2Goal" target="BlockedBallLosesSpeed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to BallStopped" source="BlockedBallLosesSpeed" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BlockedBallLosesSpeed to NOT_BallMoving2Goal" source="BlockedBallLosesSpeed" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentAttacks" source="NOT_Keeper.GKHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to OpponentAttacks" source="NOT_Back.DefHasBall" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to OpponentAttacks" source="NOT_BallInPenaltyArea" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to OpponentAttacks" source="BallInOffGoal" target="OpponentAttacks"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_Keeper.GKHasBall" source="OpponentAttacks" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_Back.DefHasBall" source="OpponentAttacks" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to BallInPenaltyArea" source="OpponentAttacks" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentAttacks to NOT_BallInOffGoal" source="OpponentAttacks" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to OpponentShoots" source="BallInPenaltyArea" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to OpponentShoots" source="NOT_BallStopped" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentShoots" source="NOT_Keeper.GKHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to OpponentShoots" source="NOT_Back.DefHasBall" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to OpponentShoots" source="NOT_BallMoving2Goal" target="OpponentShoots"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallInPenaltyArea" source="OpponentShoots" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_BallStopped" source="OpponentShoots" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_Keeper.GKHasBall" source="OpponentShoots" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to NOT_Back.DefHasBall" source="OpponentShoots" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentShoots to BallMoving2Goal" source="OpponentShoots" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallReachesCloseGoal" source="BallMoving2Goal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallReachesCloseGoal" source="NOT_BallStopped" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallReachesCloseGoal" source="NOT_Keeper.GKHasBall" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInCloseGoal to BallReachesCloseGoal" source="NOT_BallInCloseGoal" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallReachesCloseGoal" source="BallInPenaltyArea" target="BallReachesCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallMoving2Goal" source="BallReachesCloseGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallStopped" source="BallReachesCloseGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_Keeper.GKHasBall" source="BallReachesCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to BallInCloseGoal" source="BallReachesCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallReachesCloseGoal to NOT_BallInPenaltyArea" source="BallReachesCloseGoal" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to BallEntersGoal" source="BallMoving2Goal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to BallEntersGoal" source="NOT_BallStopped" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallEntersGoal" source="NOT_Keeper.GKHasBall" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInGoal to BallEntersGoal" source="NOT_BallInGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallEntersGoal" source="BallInCloseGoal" target="BallEntersGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallMoving2Goal" source="BallEntersGoal" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallStopped" source="BallEntersGoal" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_Keeper.GKHasBall" source="BallEntersGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to BallInGoal" source="BallEntersGoal" target="BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallEntersGoal to NOT_BallInCloseGoal" source="BallEntersGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallClearedFromCloseGoal" source="NOT_BallMoving2Goal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallClearedFromCloseGoal" source="NOT_Keeper.GKHasBall" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to BallClearedFromCloseGoal" source="NOT_BallInPenaltyArea" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to BallClearedFromCloseGoal" source="BallInCloseGoal" target="BallClearedFromCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallMoving2Goal" source="BallClearedFromCloseGoal" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_Keeper.GKHasBall" source="BallClearedFromCloseGoal" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to BallInPenaltyArea" source="BallClearedFromCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallClearedFromCloseGoal to NOT_BallInCloseGoal" source="BallClearedFromCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to BallLeavesPenaltyArea" source="NOT_BallMoving2Goal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to BallLeavesPenaltyArea" source="NOT_Keeper.GKHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to BallLeavesPenaltyArea" source="NOT_Back.DefHasBall" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to BallLeavesPenaltyArea" source="NOT_BallInOffGoal" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to BallLeavesPenaltyArea" source="BallInPenaltyArea" target="BallLeavesPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallMoving2Goal" source="BallLeavesPenaltyArea" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_Keeper.GKHasBall" source="BallLeavesPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_Back.DefHasBall" source="BallLeavesPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to BallInOffGoal" source="BallLeavesPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallLeavesPenaltyArea to NOT_BallInPenaltyArea" source="BallLeavesPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to OpponentRecoversBall" source="NOT_Keeper.GKHasBall" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallStopped to OpponentRecoversBall" source="BallStopped" target="OpponentRecoversBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_Keeper.GKHasBall" source="OpponentRecoversBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="OpponentRecoversBall to NOT_BallStopped" source="OpponentRecoversBall" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to CaughtBallStops" source="Keeper.GKHasBall" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to CaughtBallStops" source="BallMoving2Goal" target="CaughtBallStops"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to Keeper.GKHasBall" source="CaughtBallStops" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="CaughtBallStops to NOT_BallMoving2Goal" source="CaughtBallStops" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInCloseGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="BallInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to BallInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToPenaltyArea.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" source="Keeper.GKInGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal to NOT_Keeper.GKInGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInGoal" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKClose2Ball" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="BallInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInCloseGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInCloseGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInOffGoal to Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKClose2Ball" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to BallInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to Keeper.GKInCloseGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.GKFollowsBallToCloseGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.GKLeavesPosition" source="NOT_Keeper.GKInGoal" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.GKLeavesPosition" source="Keeper.GKInPosition" target="Keeper.GKLeavesPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInGoal" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLeavesPosition to NOT_Keeper.GKInPosition" source="Keeper.GKLeavesPosition" target="NOT_Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallMovesAwayFromGK" source="NOT_Keeper.GKHasBall" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to Keeper.BallMovesAwayFromGK" source="NOT_BallStopped" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallMovesAwayFromGK" source="Keeper.GKClose2Ball" target="Keeper.BallMovesAwayFromGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKHasBall" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_BallStopped" source="Keeper.BallMovesAwayFromGK" target="NOT_BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallMovesAwayFromGK to NOT_Keeper.GKClose2Ball" source="Keeper.BallMovesAwayFromGK" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallMoving2Goal to Keeper.GKStartsMoving" source="BallMoving2Goal" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStopped to Keeper.GKStartsMoving" source="Keeper.GKStopped" target="Keeper.GKStartsMoving"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStartsMoving to BallMoving2Goal" source="Keeper.GKStartsMoving" target="BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStartsMoving to NOT_Keeper.GKStopped" source="Keeper.GKStartsMoving" target="NOT_Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameStart to Keeper.GameEnds" source="Keeper.GameStart" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GameOver to Keeper.GameEnds" source="NOT_Keeper.GameOver" target="Keeper.GameEnds"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameEnds to Keeper.GameStart" source="Keeper.GameEnds" target="Keeper.GameStart"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameEnds to Keeper.GameOver" source="Keeper.GameEnds" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKLosesSightOfBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.GKLosesSightOfBall" source="Keeper.GKSeeBall" target="Keeper.GKLosesSightOfBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKHasBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKLosesSightOfBall to NOT_Keeper.GKSeeBall" source="Keeper.GKLosesSightOfBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKSeesBallAgain" source="NOT_Keeper.GKSeeBall" target="Keeper.GKSeesBallAgain"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeesBallAgain to Keeper.GKSeeBall" source="Keeper.GKSeesBallAgain" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefNoBall to Back.AttackerShakesOffMarker" source="Back.DefNoBall" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.AttackerShakesOffMarker" source="Back.DefMarking" target="Back.AttackerShakesOffMarker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.AttackerShakesOffMarker to Back.DefNoBall" source="Back.AttackerShakesOffMarker" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.AttackerShakesOffMarker to NOT_Back.DefMarking" source="Back.AttackerShakesOffMarker" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.MarkingEndsWithTheAttack" source="NOT_BallInPenaltyArea" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.MarkingEndsWithTheAttack" source="Back.DefMarking" target="Back.MarkingEndsWithTheAttack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_BallInPenaltyArea" source="Back.MarkingEndsWithTheAttack" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkingEndsWithTheAttack to NOT_Back.DefMarking" source="Back.MarkingEndsWithTheAttack" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefNoBall to Back.PassCollected" source="NOT_Back.DefNoBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.PassCollected" source="NOT_Keeper.GKHasBall" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefPassing to Back.PassCollected" source="Back.DefPassing" target="Back.PassCollected"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to Back.DefNoBall" source="Back.PassCollected" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to Keeper.GKHasBall" source="Back.PassCollected" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassCollected to NOT_Back.DefPassing" source="Back.PassCollected" target="NOT_Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.ThrowReachesDefender" source="NOT_Keeper.GKHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to Back.ThrowReachesDefender" source="NOT_BallMoving2Goal" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.ThrowReachesDefender" source="NOT_Back.DefHasBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefOpen to Back.ThrowReachesDefender" source="Back.DefOpen" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefNoBall to Back.ThrowReachesDefender" source="Back.DefNoBall" target="Back.ThrowReachesDefender"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Keeper.GKHasBall" source="Back.ThrowReachesDefender" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_BallMoving2Goal" source="Back.ThrowReachesDefender" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to Back.DefHasBall" source="Back.ThrowReachesDefender" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefOpen" source="Back.ThrowReachesDefender" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ThrowReachesDefender to NOT_Back.DefNoBall" source="Back.ThrowReachesDefender" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.ChanceToReceiveGone" source="NOT_Keeper.GKHasBall" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefOpen to Back.ChanceToReceiveGone" source="Back.DefOpen" target="Back.ChanceToReceiveGone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ChanceToReceiveGone to NOT_Keeper.GKHasBall" source="Back.ChanceToReceiveGone" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ChanceToReceiveGone to NOT_Back.DefOpen" source="Back.ChanceToReceiveGone" target="NOT_Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefNoBall to Back.DefenderDispossessed" source="NOT_Back.DefNoBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderDispossessed" source="Back.DefHasBall" target="Back.DefenderDispossessed"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderDispossessed to Back.DefNoBall" source="Back.DefenderDispossessed" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderDispossessed to NOT_Back.DefHasBall" source="Back.DefenderDispossessed" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.GKClose2Ball" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.CloseTheShotAngle.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.CloseTheShotAngle.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.CloseTheShotAngle.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.CloseTheShotAngle.BallStopped" source="action.Keeper.CloseTheShotAngle" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.CloseTheShotAngle.BallStopped" source="Keeper.GKSeeBall" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to Keeper.CloseTheShotAngle.BallStopped" source="NOT_BallStopped" target="Keeper.CloseTheShotAngle.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to action.Keeper.CloseTheShotAngle" source="Keeper.CloseTheShotAngle.BallStopped" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to Keeper.GKSeeBall" source="Keeper.CloseTheShotAngle.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CloseTheShotAngle.BallStopped to BallStopped" source="Keeper.CloseTheShotAngle.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.KickBall to Keeper.KickBall.NOT_GKHasBall" source="action.Keeper.KickBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKSeeBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.KickBall.NOT_GKHasBall" source="Keeper.GKHasBall" target="Keeper.KickBall.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to action.Keeper.KickBall" source="Keeper.KickBall.NOT_GKHasBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to Keeper.GKSeeBall" source="Keeper.KickBall.NOT_GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.KickBall.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.KickBall.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.CatchBall.GKHasBall" source="action.Keeper.CatchBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.CatchBall.GKHasBall" source="Keeper.GKSeeBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.CatchBall.GKHasBall" source="Keeper.GKClose2Ball" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Back.DefHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.CatchBall.GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.CatchBall.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CatchBall.GKHasBall to action.Keeper.CatchBall" source="Keeper.CatchBall.GKHasBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKSeeBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKClose2Ball" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CatchBall.GKHasBall to NOT_Back.DefHasBall" source="Keeper.CatchBall.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.CatchBall.GKHasBall to Keeper.GKHasBall" source="Keeper.CatchBall.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInCloseGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" source="Keeper.GKInCloseGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal to NOT_Keeper.GKInCloseGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInCloseGoal" target="NOT_Keeper.GKInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPenaltyArea to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" source="Keeper.GKInPenaltyArea" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea to NOT_Keeper.GKInPenaltyArea" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInPenaltyArea" target="NOT_Keeper.GKInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="NOT_Keeper.GKInGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInOffGoal to Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" source="Keeper.GKInOffGoal" target="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to Keeper.GKInGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="Keeper.GKInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal to NOT_Keeper.GKInOffGoal" source="Keeper.DefendOnGoalLine.GKInGoal.from_Keeper.GKInOffGoal" target="NOT_Keeper.GKInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.DefendOnGoalLine.BallStopped" source="action.Keeper.DefendOnGoalLine" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKSeeBall" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.DefendOnGoalLine.BallStopped" source="Keeper.GKInPosition" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallStopped to Keeper.DefendOnGoalLine.BallStopped" source="NOT_BallStopped" target="Keeper.DefendOnGoalLine.BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to action.Keeper.DefendOnGoalLine" source="Keeper.DefendOnGoalLine.BallStopped" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKSeeBall" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to Keeper.GKInPosition" source="Keeper.DefendOnGoalLine.BallStopped" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DefendOnGoalLine.BallStopped to BallStopped" source="Keeper.DefendOnGoalLine.BallStopped" target="BallStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.Go2HomePosition.GKInPosition" source="action.Keeper.Go2HomePosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKInPosition to Keeper.Go2HomePosition.GKInPosition" source="NOT_Keeper.GKInPosition" target="Keeper.Go2HomePosition.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to action.Keeper.Go2HomePosition" source="Keeper.Go2HomePosition.GKInPosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.Go2HomePosition.GKInPosition to Keeper.GKInPosition" source="Keeper.Go2HomePosition.GKInPosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="action.Keeper.GoTowardsTheBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.GoTowardsTheBall.GKClose2Ball" source="Keeper.GKSeeBall" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.GoTowardsTheBall.GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.GoTowardsTheBall.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to action.Keeper.GoTowardsTheBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKSeeBall" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GoTowardsTheBall.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.GoTowardsTheBall.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.StopGK to Keeper.StopGK.GKStopped" source="action.Keeper.StopGK" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKStopped to Keeper.StopGK.GKStopped" source="NOT_Keeper.GKStopped" target="Keeper.StopGK.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.StopGK.GKStopped to action.Keeper.StopGK" source="Keeper.StopGK.GKStopped" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.StopGK.GKStopped to Keeper.GKStopped" source="Keeper.StopGK.GKStopped" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.NOT_GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.GKTask.when.NOT_GKHasBall" source="NOT_Keeper.GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to Keeper.GKTask.when.NOT_GKHasBall.held" source="Keeper.GKTask.when.NOT_GKHasBall" target="Keeper.GKTask.when.NOT_GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall to NOT_Keeper.GKHasBall" source="Keeper.GKTask.when.NOT_GKHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.NOT_GKHasBall.held to Keeper.GKTask.call.GKDefend" source="Keeper.GKTask.when.NOT_GKHasBall.held" target="Keeper.GKTask.call.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKDefend to task.Keeper.GKDefend" source="Keeper.GKTask.call.GKDefend" target="task.Keeper.GKDefend"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKDefend to Keeper.GKDefend.begin" source="Keeper.GKTask.call.GKDefend" target="Keeper.GKDefend.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKSeeBall to Keeper.GKDefend.when.GKSeeBall" source="Keeper.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKDefend.when.GKSeeBall.held" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKDefend.when.GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall to Keeper.GKSeeBall" source="Keeper.GKDefend.when.GKSeeBall" target="Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.GKSeeBall.held to Keeper.GKDefend.call.BallInterception" source="Keeper.GKDefend.when.GKSeeBall.held" target="Keeper.GKDefend.call.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.call.BallInterception to task.Keeper.BallInterception" source="Keeper.GKDefend.call.BallInterception" target="task.Keeper.BallInterception"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.call.BallInterception to Keeper.BallInterception.begin" source="Keeper.GKDefend.call.BallInterception" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInPenaltyArea" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea" source="BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to Keeper.BallInterception.when.BallInPenaltyArea.held" source="Keeper.BallInterception.when.BallInPenaltyArea" target="Keeper.BallInterception.when.BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea to BallInPenaltyArea" source="Keeper.BallInterception.when.BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T0" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T0"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0 to Keeper.BallInterception.LeaveOrStay.T0.taken" source="Keeper.BallInterception.LeaveOrStay.T0" target="Keeper.BallInterception.LeaveOrStay.T0.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T0.taken to Keeper.BallInterception.call.LeaveGoal" source="Keeper.BallInterception.LeaveOrStay.T0.taken" target="Keeper.BallInterception.call.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to task.Keeper.LeaveGoal" source="Keeper.BallInterception.call.LeaveGoal" target="task.Keeper.LeaveGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.call.LeaveGoal to Keeper.LeaveGoal.begin" source="Keeper.BallInterception.call.LeaveGoal" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held to Keeper.LeaveGoal.start.CloseTheShotAngle" source="Keeper.LeaveGoal.when.NOT_GKClose2Ball.held" target="Keeper.LeaveGoal.start.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to action.Keeper.CloseTheShotAngle" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="action.Keeper.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CloseTheShotAngle to Keeper.LeaveGoal.CloseTheShotAngle.running" source="Keeper.LeaveGoal.start.CloseTheShotAngle" target="Keeper.LeaveGoal.CloseTheShotAngle.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CloseTheShotAngle to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="action.Keeper.CloseTheShotAngle" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CloseTheShotAngle.running to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.LeaveGoal.CloseTheShotAngle.running" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CloseTheShotAngle" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CloseTheShotAngle"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CloseTheShotAngle to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CloseTheShotAngle" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.begin to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.LeaveGoal.begin" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball" source="Keeper.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.LeaveGoal.when.GKClose2Ball.held" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.LeaveGoal.when.GKClose2Ball.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball to Keeper.GKClose2Ball" source="Keeper.LeaveGoal.when.GKClose2Ball" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T1" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1 to Keeper.LeaveGoal.KickOrCatch.T1.taken" source="Keeper.LeaveGoal.KickOrCatch.T1" target="Keeper.LeaveGoal.KickOrCatch.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T1.taken to Keeper.LeaveGoal.start.KickBall" source="Keeper.LeaveGoal.KickOrCatch.T1.taken" target="Keeper.LeaveGoal.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.KickBall to action.Keeper.KickBall" source="Keeper.LeaveGoal.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.KickBall to Keeper.LeaveGoal.KickBall.running" source="Keeper.LeaveGoal.start.KickBall" target="Keeper.LeaveGoal.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.KickBall to Keeper.LeaveGoal.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickBall.running to Keeper.LeaveGoal.stop.KickBall" source="Keeper.LeaveGoal.KickBall.running" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.KickBall" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.KickBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.KickBall to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.KickBall" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.when.GKClose2Ball.held to Keeper.LeaveGoal.KickOrCatch.T2" source="Keeper.LeaveGoal.when.GKClose2Ball.held" target="Keeper.LeaveGoal.KickOrCatch.T2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2 to Keeper.LeaveGoal.KickOrCatch.T2.taken" source="Keeper.LeaveGoal.KickOrCatch.T2" target="Keeper.LeaveGoal.KickOrCatch.T2.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.KickOrCatch.T2.taken to Keeper.LeaveGoal.start.CatchBall" source="Keeper.LeaveGoal.KickOrCatch.T2.taken" target="Keeper.LeaveGoal.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to action.Keeper.CatchBall" source="Keeper.LeaveGoal.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.start.CatchBall to Keeper.LeaveGoal.CatchBall.running" source="Keeper.LeaveGoal.start.CatchBall" target="Keeper.LeaveGoal.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall to Keeper.GKHasBall" source="Keeper.LeaveGoal.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.LeaveGoal.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.CatchBall.running to Keeper.LeaveGoal.stop.CatchBall_2" source="Keeper.LeaveGoal.CatchBall.running" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.LeaveGoal.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.LeaveGoal.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to Keeper.LeaveGoal.loop" source="Keeper.LeaveGoal.stop.CatchBall_2" target="Keeper.LeaveGoal.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.LeaveGoal.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.exit" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.LeaveGoal.loop.exit" source="Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.LeaveGoal.end" source="Keeper.LeaveGoal.loop.exit" target="Keeper.LeaveGoal.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.exit to Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop to Keeper.LeaveGoal.loop.again" source="Keeper.LeaveGoal.loop" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.LeaveGoal.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.LeaveGoal.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.again to Keeper.LeaveGoal.begin" source="Keeper.LeaveGoal.loop.again" target="Keeper.LeaveGoal.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.loop.again to NOT_Keeper.GKHasBall" source="Keeper.LeaveGoal.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.end to Keeper.LeaveGoal.finish" source="Keeper.LeaveGoal.end" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.LeaveGoal to Keeper.LeaveGoal.finish" source="task.Keeper.LeaveGoal" target="Keeper.LeaveGoal.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.LeaveGoal.finish to Keeper.BallInterception.loop" source="Keeper.LeaveGoal.finish" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.T1" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.T1"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1 to Keeper.BallInterception.LeaveOrStay.T1.taken" source="Keeper.BallInterception.LeaveOrStay.T1" target="Keeper.BallInterception.LeaveOrStay.T1.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.T1.taken to Keeper.BallInterception.start.DefendOnGoalLine" source="Keeper.BallInterception.LeaveOrStay.T1.taken" target="Keeper.BallInterception.start.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine to Keeper.BallInterception.DefendOnGoalLine.running" source="Keeper.BallInterception.start.DefendOnGoalLine" target="Keeper.BallInterception.DefendOnGoalLine.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running to Keeper.BallInterception.stop.DefendOnGoalLine" source="Keeper.BallInterception.DefendOnGoalLine.running" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInPenaltyArea.held to Keeper.BallInterception.LeaveOrStay.Back" source="Keeper.BallInterception.when.BallInPenaltyArea.held" target="Keeper.BallInterception.LeaveOrStay.Back"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back to Keeper.BallInterception.LeaveOrStay.Back.taken" source="Keeper.BallInterception.LeaveOrStay.Back" target="Keeper.BallInterception.LeaveOrStay.Back.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.LeaveOrStay.Back.taken to Keeper.BallInterception.start.Go2HomePosition" source="Keeper.BallInterception.LeaveOrStay.Back.taken" target="Keeper.BallInterception.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition to Keeper.BallInterception.Go2HomePosition.running" source="Keeper.BallInterception.start.Go2HomePosition" target="Keeper.BallInterception.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.BallInterception.Go2HomePosition.running" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.BallInterception.after.Go2HomePosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.BallInterception.after.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition to Keeper.BallInterception.start.DefendOnGoalLine_2" source="Keeper.BallInterception.after.Go2HomePosition" target="Keeper.BallInterception.start.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_2 to Keeper.BallInterception.DefendOnGoalLine.running_2" source="Keeper.BallInterception.start.DefendOnGoalLine_2" target="Keeper.BallInterception.DefendOnGoalLine.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_2 to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="Keeper.BallInterception.DefendOnGoalLine.running_2" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Keeper.BallInterception.stop.DefendOnGoalLine_2" source="NOT_BallInPenaltyArea" target="Keeper.BallInterception.stop.DefendOnGoalLine_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_2 to NOT_BallInPenaltyArea" source="Keeper.BallInterception.stop.DefendOnGoalLine_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInCloseGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal" source="BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to Keeper.BallInterception.when.BallInCloseGoal.held" source="Keeper.BallInterception.when.BallInCloseGoal" target="Keeper.BallInterception.when.BallInCloseGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal to BallInCloseGoal" source="Keeper.BallInterception.when.BallInCloseGoal" target="BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInCloseGoal.held to Keeper.BallInterception.start.GoTowardsTheBall" source="Keeper.BallInterception.when.BallInCloseGoal.held" target="Keeper.BallInterception.start.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to action.Keeper.GoTowardsTheBall" source="Keeper.BallInterception.start.GoTowardsTheBall" target="action.Keeper.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.GoTowardsTheBall to Keeper.BallInterception.GoTowardsTheBall.running" source="Keeper.BallInterception.start.GoTowardsTheBall" target="Keeper.BallInterception.GoTowardsTheBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.GoTowardsTheBall to Keeper.BallInterception.stop.GoTowardsTheBall" source="action.Keeper.GoTowardsTheBall" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.GoTowardsTheBall.running to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.BallInterception.GoTowardsTheBall.running" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKClose2Ball to Keeper.BallInterception.stop.GoTowardsTheBall" source="Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.BallInterception.after.GoTowardsTheBall" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.BallInterception.after.GoTowardsTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.GoTowardsTheBall to Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.GoTowardsTheBall" target="Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.GoTowardsTheBall to Keeper.BallInterception.start.CatchBall" source="Keeper.BallInterception.after.GoTowardsTheBall" target="Keeper.BallInterception.start.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.CatchBall to action.Keeper.CatchBall" source="Keeper.BallInterception.start.CatchBall" target="action.Keeper.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.CatchBall to Keeper.BallInterception.CatchBall.running" source="Keeper.BallInterception.start.CatchBall" target="Keeper.BallInterception.CatchBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.stop.CatchBall" source="Keeper.GKHasBall" target="Keeper.BallInterception.stop.CatchBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall to Keeper.GKHasBall" source="Keeper.BallInterception.stop.CatchBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.CatchBall to Keeper.BallInterception.stop.CatchBall_2" source="action.Keeper.CatchBall" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.CatchBall.running to Keeper.BallInterception.stop.CatchBall_2" source="Keeper.BallInterception.CatchBall.running" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKClose2Ball to Keeper.BallInterception.stop.CatchBall_2" source="NOT_Keeper.GKClose2Ball" target="Keeper.BallInterception.stop.CatchBall_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.CatchBall_2" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.CatchBall_2 to NOT_Keeper.GKClose2Ball" source="Keeper.BallInterception.stop.CatchBall_2" target="NOT_Keeper.GKClose2Ball"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.begin to Keeper.BallInterception.when.BallInOffGoal" source="Keeper.BallInterception.begin" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal" source="BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to Keeper.BallInterception.when.BallInOffGoal.held" source="Keeper.BallInterception.when.BallInOffGoal" target="Keeper.BallInterception.when.BallInOffGoal.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal to BallInOffGoal" source="Keeper.BallInterception.when.BallInOffGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.when.BallInOffGoal.held to Keeper.BallInterception.start.Go2HomePosition_2" source="Keeper.BallInterception.when.BallInOffGoal.held" target="Keeper.BallInterception.start.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to action.Keeper.Go2HomePosition" source="Keeper.BallInterception.start.Go2HomePosition_2" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.Go2HomePosition_2 to Keeper.BallInterception.Go2HomePosition.running_2" source="Keeper.BallInterception.start.Go2HomePosition_2" target="Keeper.BallInterception.Go2HomePosition.running_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="action.Keeper.Go2HomePosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.Go2HomePosition.running_2 to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.BallInterception.Go2HomePosition.running_2" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.BallInterception.stop.Go2HomePosition_2" source="Keeper.GKInPosition" target="Keeper.BallInterception.stop.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.BallInterception.after.Go2HomePosition_2" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.BallInterception.after.Go2HomePosition_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.Go2HomePosition_2 to Keeper.GKInPosition" source="Keeper.BallInterception.stop.Go2HomePosition_2" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.after.Go2HomePosition_2 to Keeper.BallInterception.start.DefendOnGoalLine_3" source="Keeper.BallInterception.after.Go2HomePosition_2" target="Keeper.BallInterception.start.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to action.Keeper.DefendOnGoalLine" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="action.Keeper.DefendOnGoalLine"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.start.DefendOnGoalLine_3 to Keeper.BallInterception.DefendOnGoalLine.running_3" source="Keeper.BallInterception.start.DefendOnGoalLine_3" target="Keeper.BallInterception.DefendOnGoalLine.running_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.DefendOnGoalLine to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="action.Keeper.DefendOnGoalLine" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.DefendOnGoalLine.running_3 to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="Keeper.BallInterception.DefendOnGoalLine.running_3" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to Keeper.BallInterception.stop.DefendOnGoalLine_3" source="NOT_BallInOffGoal" target="Keeper.BallInterception.stop.DefendOnGoalLine_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to Keeper.BallInterception.loop" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="Keeper.BallInterception.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.stop.DefendOnGoalLine_3 to NOT_BallInOffGoal" source="Keeper.BallInterception.stop.DefendOnGoalLine_3" target="NOT_BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.exit" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.BallInterception.loop.exit" source="Keeper.GKHasBall" target="Keeper.BallInterception.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.BallInterception.end" source="Keeper.BallInterception.loop.exit" target="Keeper.BallInterception.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.exit to Keeper.GKHasBall" source="Keeper.BallInterception.loop.exit" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop to Keeper.BallInterception.loop.again" source="Keeper.BallInterception.loop" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.BallInterception.loop.again" source="NOT_Keeper.GKHasBall" target="Keeper.BallInterception.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.again to Keeper.BallInterception.begin" source="Keeper.BallInterception.loop.again" target="Keeper.BallInterception.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.loop.again to NOT_Keeper.GKHasBall" source="Keeper.BallInterception.loop.again" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.end to Keeper.BallInterception.finish" source="Keeper.BallInterception.end" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.BallInterception to Keeper.BallInterception.finish" source="task.Keeper.BallInterception" target="Keeper.BallInterception.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.BallInterception.finish to Keeper.GKDefend.end" source="Keeper.BallInterception.finish" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.begin to Keeper.GKDefend.when.NOT_GKSeeBall" source="Keeper.GKDefend.begin" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall" source="NOT_Keeper.GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to Keeper.GKDefend.when.NOT_GKSeeBall.held" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="Keeper.GKDefend.when.NOT_GKSeeBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall to NOT_Keeper.GKSeeBall" source="Keeper.GKDefend.when.NOT_GKSeeBall" target="NOT_Keeper.GKSeeBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.when.NOT_GKSeeBall.held to Keeper.GKDefend.start.Go2HomePosition" source="Keeper.GKDefend.when.NOT_GKSeeBall.held" target="Keeper.GKDefend.start.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to action.Keeper.Go2HomePosition" source="Keeper.GKDefend.start.Go2HomePosition" target="action.Keeper.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.start.Go2HomePosition to Keeper.GKDefend.Go2HomePosition.running" source="Keeper.GKDefend.start.Go2HomePosition" target="Keeper.GKDefend.Go2HomePosition.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.Go2HomePosition to Keeper.GKDefend.stop.Go2HomePosition" source="action.Keeper.Go2HomePosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.Go2HomePosition.running to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKDefend.Go2HomePosition.running" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKInPosition to Keeper.GKDefend.stop.Go2HomePosition" source="Keeper.GKInPosition" target="Keeper.GKDefend.stop.Go2HomePosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKDefend.end" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKDefend.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.stop.Go2HomePosition to Keeper.GKInPosition" source="Keeper.GKDefend.stop.Go2HomePosition" target="Keeper.GKInPosition"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.end to Keeper.GKDefend.finish" source="Keeper.GKDefend.end" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKDefend to Keeper.GKDefend.finish" source="task.Keeper.GKDefend" target="Keeper.GKDefend.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKDefend.finish to Keeper.GKTask.loop" source="Keeper.GKDefend.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.begin to Keeper.GKTask.when.GKHasBall" source="Keeper.GKTask.begin" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Keeper.GKTask.when.GKHasBall" source="Keeper.GKHasBall" target="Keeper.GKTask.when.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKTask.when.GKHasBall.held" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKTask.when.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall to Keeper.GKHasBall" source="Keeper.GKTask.when.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.when.GKHasBall.held to Keeper.GKTask.call.DistributeBall2Teammates" source="Keeper.GKTask.when.GKHasBall.held" target="Keeper.GKTask.call.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to task.Keeper.DistributeBall2Teammates" source="Keeper.GKTask.call.DistributeBall2Teammates" target="task.Keeper.DistributeBall2Teammates"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.begin" source="Keeper.GKTask.call.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.begin to Keeper.DistributeBall2Teammates.start.KickBall" source="Keeper.DistributeBall2Teammates.begin" target="Keeper.DistributeBall2Teammates.start.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to action.Keeper.KickBall" source="Keeper.DistributeBall2Teammates.start.KickBall" target="action.Keeper.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.start.KickBall to Keeper.DistributeBall2Teammates.KickBall.running" source="Keeper.DistributeBall2Teammates.start.KickBall" target="Keeper.DistributeBall2Teammates.KickBall.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.KickBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="action.Keeper.KickBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.KickBall.running to Keeper.DistributeBall2Teammates.stop.KickBall" source="Keeper.DistributeBall2Teammates.KickBall.running" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Keeper.DistributeBall2Teammates.stop.KickBall" source="NOT_Keeper.GKHasBall" target="Keeper.DistributeBall2Teammates.stop.KickBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to Keeper.DistributeBall2Teammates.end" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="Keeper.DistributeBall2Teammates.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.stop.KickBall to NOT_Keeper.GKHasBall" source="Keeper.DistributeBall2Teammates.stop.KickBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.end to Keeper.DistributeBall2Teammates.finish" source="Keeper.DistributeBall2Teammates.end" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.DistributeBall2Teammates to Keeper.DistributeBall2Teammates.finish" source="task.Keeper.DistributeBall2Teammates" target="Keeper.DistributeBall2Teammates.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.DistributeBall2Teammates.finish to Keeper.GKTask.loop" source="Keeper.DistributeBall2Teammates.finish" target="Keeper.GKTask.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.exit" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GameOver to Keeper.GKTask.loop.exit" source="Keeper.GameOver" target="Keeper.GKTask.loop.exit"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GKTask.after.loop" source="Keeper.GKTask.loop.exit" target="Keeper.GKTask.after.loop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.exit to Keeper.GameOver" source="Keeper.GKTask.loop.exit" target="Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop to Keeper.GKTask.loop.again" source="Keeper.GKTask.loop" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GameOver to Keeper.GKTask.loop.again" source="NOT_Keeper.GameOver" target="Keeper.GKTask.loop.again"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.again to Keeper.GKTask.begin" source="Keeper.GKTask.loop.again" target="Keeper.GKTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.loop.again to NOT_Keeper.GameOver" source="Keeper.GKTask.loop.again" target="NOT_Keeper.GameOver"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.after.loop to Keeper.GKTask.call.GKStop" source="Keeper.GKTask.after.loop" target="Keeper.GKTask.call.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKStop to task.Keeper.GKStop" source="Keeper.GKTask.call.GKStop" target="task.Keeper.GKStop"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.call.GKStop to Keeper.GKStop.begin" source="Keeper.GKTask.call.GKStop" target="Keeper.GKStop.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.begin to Keeper.GKStop.start.StopGK" source="Keeper.GKStop.begin" target="Keeper.GKStop.start.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.start.StopGK to action.Keeper.StopGK" source="Keeper.GKStop.start.StopGK" target="action.Keeper.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.start.StopGK to Keeper.GKStop.StopGK.running" source="Keeper.GKStop.start.StopGK" target="Keeper.GKStop.StopGK.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Keeper.StopGK to Keeper.GKStop.stop.StopGK" source="action.Keeper.StopGK" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.StopGK.running to Keeper.GKStop.stop.StopGK" source="Keeper.GKStop.StopGK.running" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStopped to Keeper.GKStop.stop.StopGK" source="Keeper.GKStopped" target="Keeper.GKStop.stop.StopGK"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStop.end" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStop.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.stop.StopGK to Keeper.GKStopped" source="Keeper.GKStop.stop.StopGK" target="Keeper.GKStopped"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.end to Keeper.GKStop.finish" source="Keeper.GKStop.end" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKStop to Keeper.GKStop.finish" source="task.Keeper.GKStop" target="Keeper.GKStop.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKStop.finish to Keeper.GKTask.end" source="Keeper.GKStop.finish" target="Keeper.GKTask.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.end to Keeper.GKTask.finish" source="Keeper.GKTask.end" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Keeper.GKTask to Keeper.GKTask.finish" source="task.Keeper.GKTask" target="Keeper.GKTask.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKTask.finish to Keeper.plan.done" source="Keeper.GKTask.finish" target="Keeper.plan.done"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.PassBackToKeeper to Back.PassBackToKeeper.DefPassing" source="action.Back.PassBackToKeeper" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefPassing to Back.PassBackToKeeper.DefPassing" source="NOT_Back.DefPassing" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.PassBackToKeeper.DefPassing" source="Back.DefHasBall" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassBackToKeeper.DefPassing to action.Back.PassBackToKeeper" source="Back.PassBackToKeeper.DefPassing" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassBackToKeeper.DefPassing to Back.DefPassing" source="Back.PassBackToKeeper.DefPassing" target="Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PassBackToKeeper.DefPassing to NOT_Back.DefHasBall" source="Back.PassBackToKeeper.DefPassing" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="BallInGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to NOT_BallInGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="NOT_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInCloseGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="BallInCloseGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to NOT_BallInCloseGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.LetBallGo to Back.LetBallGo.DefNoBall" source="action.Back.LetBallGo" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefNoBall to Back.LetBallGo.DefNoBall" source="NOT_Back.DefNoBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.LetBallGo.DefNoBall" source="Back.DefHasBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.LetBallGo.DefNoBall to action.Back.LetBallGo" source="Back.LetBallGo.DefNoBall" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.LetBallGo.DefNoBall to Back.DefNoBall" source="Back.LetBallGo.DefNoBall" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.LetBallGo.DefNoBall to NOT_Back.DefHasBall" source="Back.LetBallGo.DefNoBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.GetOpen to Back.GetOpen.DefOpen" source="action.Back.GetOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Back.GetOpen.DefOpen" source="Keeper.GKHasBall" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefOpen to Back.GetOpen.DefOpen" source="NOT_Back.DefOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.GetOpen.DefOpen to action.Back.GetOpen" source="Back.GetOpen.DefOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.GetOpen.DefOpen to Keeper.GKHasBall" source="Back.GetOpen.DefOpen" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.GetOpen.DefOpen to Back.DefOpen" source="Back.GetOpen.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.MarkAttacker to Back.MarkAttacker.DefMarking" source="action.Back.MarkAttacker" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.MarkAttacker.DefMarking" source="BallInPenaltyArea" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefMarking to Back.MarkAttacker.DefMarking" source="NOT_Back.DefMarking" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkAttacker.DefMarking to action.Back.MarkAttacker" source="Back.MarkAttacker.DefMarking" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkAttacker.DefMarking to BallInPenaltyArea" source="Back.MarkAttacker.DefMarking" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.MarkAttacker.DefMarking to Back.DefMarking" source="Back.MarkAttacker.DefMarking" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.TackleAttacker to Back.TackleAttacker.DefHasBall" source="action.Back.TackleAttacker" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.TackleAttacker.DefHasBall" source="Back.DefMarking" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.TackleAttacker.DefHasBall" source="BallInPenaltyArea" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallMoving2Goal to Back.TackleAttacker.DefHasBall" source="NOT_BallMoving2Goal" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Keeper.GKHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Back.DefHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefNoBall to Back.TackleAttacker.DefHasBall" source="Back.DefNoBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to action.Back.TackleAttacker" source="Back.TackleAttacker.DefHasBall" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefMarking" source="Back.TackleAttacker.DefHasBall" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to BallInPenaltyArea" source="Back.TackleAttacker.DefHasBall" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_BallMoving2Goal" source="Back.TackleAttacker.DefHasBall" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Keeper.GKHasBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefHasBall" source="Back.TackleAttacker.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Back.DefNoBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.HoldZone.DefOpen" source="action.Back.HoldZone" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefOpen to Back.HoldZone.DefOpen" source="NOT_Back.DefOpen" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.HoldZone.DefOpen to action.Back.HoldZone" source="Back.HoldZone.DefOpen" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.HoldZone.DefOpen to Back.DefOpen" source="Back.HoldZone.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.DefHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderTask.when.DefHasBall" source="Back.DefHasBall" target="Back.DefenderTask.when.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefenderTask.when.DefHasBall.held" source="Back.DefenderTask.when.DefHasBall" target="Back.DefenderTask.when.DefHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall to Back.DefHasBall" source="Back.DefenderTask.when.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.DefHasBall.held to Back.DefenderTask.call.PlayTheBall" source="Back.DefenderTask.when.DefHasBall.held" target="Back.DefenderTask.call.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.PlayTheBall to task.Back.PlayTheBall" source="Back.DefenderTask.call.PlayTheBall" target="task.Back.PlayTheBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.PlayTheBall to Back.PlayTheBall.begin" source="Back.DefenderTask.call.PlayTheBall" target="Back.PlayTheBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.PassBack" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.PassBack"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack to Back.PlayTheBall.PassOrClear.PassBack.taken" source="Back.PlayTheBall.PassOrClear.PassBack" target="Back.PlayTheBall.PassOrClear.PassBack.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.PassBack.taken to Back.PlayTheBall.start.PassBackToKeeper" source="Back.PlayTheBall.PassOrClear.PassBack.taken" target="Back.PlayTheBall.start.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to action.Back.PassBackToKeeper" source="Back.PlayTheBall.start.PassBackToKeeper" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.PassBackToKeeper to Back.PlayTheBall.PassBackToKeeper.running" source="Back.PlayTheBall.start.PassBackToKeeper" target="Back.PlayTheBall.PassBackToKeeper.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.PassBackToKeeper to Back.PlayTheBall.stop.PassBackToKeeper" source="action.Back.PassBackToKeeper" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassBackToKeeper.running to Back.PlayTheBall.stop.PassBackToKeeper" source="Back.PlayTheBall.PassBackToKeeper.running" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.PassBackToKeeper" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to Back.PlayTheBall.end" source="Back.PlayTheBall.stop.PassBackToKeeper" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.PassBackToKeeper to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.PassBackToKeeper" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.begin to Back.PlayTheBall.PassOrClear.Clear" source="Back.PlayTheBall.begin" target="Back.PlayTheBall.PassOrClear.Clear"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear to Back.PlayTheBall.PassOrClear.Clear.taken" source="Back.PlayTheBall.PassOrClear.Clear" target="Back.PlayTheBall.PassOrClear.Clear.taken"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.PassOrClear.Clear.taken to Back.PlayTheBall.start.ClearBallUpfield" source="Back.PlayTheBall.PassOrClear.Clear.taken" target="Back.PlayTheBall.start.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to action.Back.ClearBallUpfield" source="Back.PlayTheBall.start.ClearBallUpfield" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.start.ClearBallUpfield to Back.PlayTheBall.ClearBallUpfield.running" source="Back.PlayTheBall.start.ClearBallUpfield" target="Back.PlayTheBall.ClearBallUpfield.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInOffGoal to Back.PlayTheBall.stop.ClearBallUpfield" source="BallInOffGoal" target="Back.PlayTheBall.stop.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield to BallInOffGoal" source="Back.PlayTheBall.stop.ClearBallUpfield" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.ClearBallUpfield to Back.PlayTheBall.stop.ClearBallUpfield_2" source="action.Back.ClearBallUpfield" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.ClearBallUpfield.running to Back.PlayTheBall.stop.ClearBallUpfield_2" source="Back.PlayTheBall.ClearBallUpfield.running" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.PlayTheBall.stop.ClearBallUpfield_2" source="NOT_Back.DefHasBall" target="Back.PlayTheBall.stop.ClearBallUpfield_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to Back.PlayTheBall.after.ClearBallUpfield" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="Back.PlayTheBall.after.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.stop.ClearBallUpfield_2 to NOT_Back.DefHasBall" source="Back.PlayTheBall.stop.ClearBallUpfield_2" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.after.ClearBallUpfield to Back.PlayTheBall.call.ReleaseBall" source="Back.PlayTheBall.after.ClearBallUpfield" target="Back.PlayTheBall.call.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to task.Back.ReleaseBall" source="Back.PlayTheBall.call.ReleaseBall" target="task.Back.ReleaseBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.call.ReleaseBall to Back.ReleaseBall.begin" source="Back.PlayTheBall.call.ReleaseBall" target="Back.ReleaseBall.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.begin to Back.ReleaseBall.start.LetBallGo" source="Back.ReleaseBall.begin" target="Back.ReleaseBall.start.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.start.LetBallGo to action.Back.LetBallGo" source="Back.ReleaseBall.start.LetBallGo" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.start.LetBallGo to Back.ReleaseBall.LetBallGo.running" source="Back.ReleaseBall.start.LetBallGo" target="Back.ReleaseBall.LetBallGo.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.LetBallGo to Back.ReleaseBall.stop.LetBallGo" source="action.Back.LetBallGo" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.LetBallGo.running to Back.ReleaseBall.stop.LetBallGo" source="Back.ReleaseBall.LetBallGo.running" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.ReleaseBall.stop.LetBallGo" source="NOT_Back.DefHasBall" target="Back.ReleaseBall.stop.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to Back.ReleaseBall.end" source="Back.ReleaseBall.stop.LetBallGo" target="Back.ReleaseBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.stop.LetBallGo to NOT_Back.DefHasBall" source="Back.ReleaseBall.stop.LetBallGo" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.end to Back.ReleaseBall.finish" source="Back.ReleaseBall.end" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.ReleaseBall to Back.ReleaseBall.finish" source="task.Back.ReleaseBall" target="Back.ReleaseBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.ReleaseBall.finish to Back.PlayTheBall.end" source="Back.ReleaseBall.finish" target="Back.PlayTheBall.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.end to Back.PlayTheBall.finish" source="Back.PlayTheBall.end" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.PlayTheBall to Back.PlayTheBall.finish" source="task.Back.PlayTheBall" target="Back.PlayTheBall.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.PlayTheBall.finish to Back.DefenderTask.begin" source="Back.PlayTheBall.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" source="Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall to Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held to Back.DefenderTask.start.GetOpen" source="Back.DefenderTask.when.NOT_DefHasBall_Keeper.GKHasBall.held" target="Back.DefenderTask.start.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.GetOpen to action.Back.GetOpen" source="Back.DefenderTask.start.GetOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.GetOpen to Back.DefenderTask.GetOpen.running" source="Back.DefenderTask.start.GetOpen" target="Back.DefenderTask.GetOpen.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.GetOpen to Back.DefenderTask.stop.GetOpen" source="action.Back.GetOpen" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.GetOpen.running to Back.DefenderTask.stop.GetOpen" source="Back.DefenderTask.GetOpen.running" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.stop.GetOpen" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.stop.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.GetOpen to Back.DefenderTask.begin" source="Back.DefenderTask.stop.GetOpen" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.GetOpen to NOT_Keeper.GKHasBall" source="Back.DefenderTask.stop.GetOpen" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea to BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held to Back.DefenderTask.call.Engage" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_BallInPenaltyArea.held" target="Back.DefenderTask.call.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.Engage to task.Back.Engage" source="Back.DefenderTask.call.Engage" target="task.Back.Engage"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.call.Engage to Back.Engage.begin" source="Back.DefenderTask.call.Engage" target="Back.Engage.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.begin to Back.Engage.start.MarkAttacker" source="Back.Engage.begin" target="Back.Engage.start.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.MarkAttacker to action.Back.MarkAttacker" source="Back.Engage.start.MarkAttacker" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.MarkAttacker to Back.Engage.MarkAttacker.running" source="Back.Engage.start.MarkAttacker" target="Back.Engage.MarkAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefMarking to Back.Engage.stop.MarkAttacker" source="Back.DefMarking" target="Back.Engage.stop.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker to Back.DefMarking" source="Back.Engage.stop.MarkAttacker" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.MarkAttacker to Back.Engage.stop.MarkAttacker_2" source="action.Back.MarkAttacker" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.MarkAttacker.running to Back.Engage.stop.MarkAttacker_2" source="Back.Engage.MarkAttacker.running" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.Engage.stop.MarkAttacker_2" source="NOT_BallInPenaltyArea" target="Back.Engage.stop.MarkAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to Back.Engage.after.MarkAttacker" source="Back.Engage.stop.MarkAttacker_2" target="Back.Engage.after.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.MarkAttacker_2 to NOT_BallInPenaltyArea" source="Back.Engage.stop.MarkAttacker_2" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.after.MarkAttacker to Back.Engage.start.TackleAttacker" source="Back.Engage.after.MarkAttacker" target="Back.Engage.start.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.TackleAttacker to action.Back.TackleAttacker" source="Back.Engage.start.TackleAttacker" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.start.TackleAttacker to Back.Engage.TackleAttacker.running" source="Back.Engage.start.TackleAttacker" target="Back.Engage.TackleAttacker.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.Engage.stop.TackleAttacker" source="Back.DefHasBall" target="Back.Engage.stop.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.Engage.end" source="Back.Engage.stop.TackleAttacker" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker to Back.DefHasBall" source="Back.Engage.stop.TackleAttacker" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.TackleAttacker to Back.Engage.stop.TackleAttacker_2" source="action.Back.TackleAttacker" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.TackleAttacker.running to Back.Engage.stop.TackleAttacker_2" source="Back.Engage.TackleAttacker.running" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefMarking to Back.Engage.stop.TackleAttacker_2" source="NOT_Back.DefMarking" target="Back.Engage.stop.TackleAttacker_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to Back.Engage.end" source="Back.Engage.stop.TackleAttacker_2" target="Back.Engage.end"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.stop.TackleAttacker_2 to NOT_Back.DefMarking" source="Back.Engage.stop.TackleAttacker_2" target="NOT_Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.end to Back.Engage.finish" source="Back.Engage.end" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="task.Back.Engage to Back.Engage.finish" source="task.Back.Engage" target="Back.Engage.finish"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.Engage.finish to Back.DefenderTask.begin" source="Back.Engage.finish" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.begin to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="Back.DefenderTask.begin" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Back.DefHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Back.DefHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_Keeper.GKHasBall to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_Keeper.GKHasBall" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" source="NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Back.DefHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_Keeper.GKHasBall" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held to Back.DefenderTask.start.HoldZone" source="Back.DefenderTask.when.NOT_DefHasBall_NOT_Keeper.GKHasBall_NOT_BallInPenaltyArea.held" target="Back.DefenderTask.start.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.HoldZone to action.Back.HoldZone" source="Back.DefenderTask.start.HoldZone" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.start.HoldZone to Back.DefenderTask.HoldZone.running" source="Back.DefenderTask.start.HoldZone" target="Back.DefenderTask.HoldZone.running"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="BallInPenaltyArea to Back.DefenderTask.stop.HoldZone" source="BallInPenaltyArea" target="Back.DefenderTask.stop.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone to BallInPenaltyArea" source="Back.DefenderTask.stop.HoldZone" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_2" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_2" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Keeper.GKHasBall to Back.DefenderTask.stop.HoldZone_2" source="Keeper.GKHasBall" target="Back.DefenderTask.stop.HoldZone_2"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_2" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_2 to Keeper.GKHasBall" source="Back.DefenderTask.stop.HoldZone_2" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="action.Back.HoldZone to Back.DefenderTask.stop.HoldZone_3" source="action.Back.HoldZone" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.HoldZone.running to Back.DefenderTask.stop.HoldZone_3" source="Back.DefenderTask.HoldZone.running" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefHasBall to Back.DefenderTask.stop.HoldZone_3" source="Back.DefHasBall" target="Back.DefenderTask.stop.HoldZone_3"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefenderTask.begin" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefenderTask.begin"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
<arc id="Back.DefenderTask.stop.HoldZone_3 to Back.DefHasBall" source="Back.DefenderTask.stop.HoldZone_3" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/></arc>
</net>
</pnml>
